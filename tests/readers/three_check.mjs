// Our exports read by three.js' own loaders, headless (no DOM): BVHLoader and FBXLoader.
//   node three_check.mjs bvh|fbx FILE EXPECTED.json NODE_DIR
// NODE_DIR holds node_modules/three (setup.sh installs it from tests/readers/package.json).
// EXPECTED.json: {"height": h, "joints": [{"name": n, "bone": b, "at": "head" | "tail"}, ...],
//                 "frames": {"<file frame>": [[x, y, z], ...]}, "fps": f} with our world joint
// positions in the file's units. "tail" (BVH) is a joint written as its parent's End Site, which
// BVHLoader makes a bone named ENDSITE under that parent.
// The animation plays through THREE.AnimationMixer, as an app would play it; each frame's world
// positions come from the bones' matrixWorld. Exits 1 on any difference beyond 1e-4 of the height.
import { readFileSync } from 'node:fs';
import { pathToFileURL } from 'node:url';

const [mode, file, expectedPath, nodeDir] = process.argv.slice(2);
const threeDir = `${nodeDir}/node_modules/three`;
// The module the loaders import as 'three' (the package's "import" entry): one THREE for both.
const THREE = await import(pathToFileURL(`${threeDir}/build/three.module.js`).href);
const expected = JSON.parse(readFileSync(expectedPath, 'utf8'));

function fail(message) {
  console.log(`three_check: ${message}`);
  process.exit(1);
}

async function load() {
  if (mode === 'bvh') {
    const { BVHLoader } = await import(pathToFileURL(`${threeDir}/examples/jsm/loaders/BVHLoader.js`).href);
    const { skeleton, clip } = new BVHLoader().parse(readFileSync(file, 'utf8'));
    return { root: skeleton.bones[0], clip, bones: skeleton.bones.length };
  }
  if (mode === 'fbx') {
    const { FBXLoader } = await import(pathToFileURL(`${threeDir}/examples/jsm/loaders/FBXLoader.js`).href);
    const bytes = readFileSync(file);
    const group = new FBXLoader().parse(bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.length), '');
    if (group.animations.length !== 1) fail(`expected one animation, found ${group.animations.length}`);
    let bones = 0;
    group.traverse((o) => { if (o.isBone) ++bones; });
    return { root: group, clip: group.animations[0], bones };
  }
  fail(`unknown mode ${mode}`);
}

// Warnings and errors of the loaders (console.error on a malformed file) fail the check.
for (const level of ['warn', 'error']) {
  const original = console[level];
  console[level] = (...args) => {
    original(...args);
    fail(`the loader said: ${args.join(' ')}`);
  };
}

const { root, clip, bones } = await load();
const mixer = new THREE.AnimationMixer(root);
const action = mixer.clipAction(clip);
action.setLoop(THREE.LoopOnce, 1);
action.clampWhenFinished = true; // the last frame is at the clip's duration: hold it, do not wrap
action.play();

function findBone(joint) {
  const name = mode === 'fbx' ? THREE.PropertyBinding.sanitizeNodeName(joint.bone) : joint.bone;
  const owner = root.getObjectByName(name);
  if (!owner) fail(`no bone named ${name}`);
  if (joint.at === 'head') return owner;
  const end = owner.children.find((c) => c.name === 'ENDSITE');
  if (!end) fail(`bone ${name} has no End Site`);
  return end;
}
const targets = expected.joints.map(findBone);

const times = clip.tracks[0].times;
const tolerance = 1e-4 * expected.height;
let worst = 0;
let checked = 0;
const position = new THREE.Vector3();
for (const [frame, positions] of Object.entries(expected.frames)) {
  const f = Number(frame);
  // BVH keys sit at i * Frame Time; FBX keys at the frame's time in seconds.
  const t = mode === 'bvh' ? times[f] : f / expected.fps;
  if (t === undefined) fail(`frame ${f} is past the clip's ${times.length} keys`);
  mixer.setTime(t);
  root.updateMatrixWorld(true);
  targets.forEach((bone, i) => {
    bone.getWorldPosition(position);
    const want = positions[i];
    const err = Math.max(Math.abs(position.x - want[0]), Math.abs(position.y - want[1]), Math.abs(position.z - want[2]));
    worst = Math.max(worst, err);
    ++checked;
    if (!(err <= tolerance))
      fail(`frame ${f} joint ${expected.joints[i].name} at ${position.toArray()}, expected ${want} (error ${err} > ${tolerance})`);
  });
}
console.log(`three_check: ok ${JSON.stringify({ reader: mode === 'bvh' ? 'BVHLoader' : 'FBXLoader', three: THREE.REVISION,
  bones, frames: Object.keys(expected.frames).length, checked, max_error: worst, relative: worst / expected.height })}`);
