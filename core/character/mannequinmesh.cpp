// The mannequin's wooden body, built from its rest skeleton (docs/mannequin.md, "Mesh").
#include "character/mannequin.h"
#include "character/meshbuilder.h"

#include <cmath>

namespace linea {

namespace {

const Vec3f kWood{0.70f, 0.46f, 0.24f};      // light wood, linear RGB
const Vec3f kJointWood{0.56f, 0.35f, 0.17f}; // balls a shade darker so the joints read
constexpr int kRings = 10, kSegments = 16;

/** Orthonormal frame whose second column is `axis`. */
Mat3 frameAlong(const Vec3 &axis)
{
    const Vec3 y = axis.normalized();
    const Vec3 helper = std::abs(y.z()) < 0.9 ? Vec3::UnitZ() : Vec3::UnitX();
    const Vec3 x = helper.cross(y).normalized();
    Mat3 m;
    m << x, y, x.cross(y);
    return m;
}

class MannequinBody
{
public:
    explicit MannequinBody(const Skeleton &skeleton) : mSkeleton(skeleton)
    {
        for (const RigidTransform &t : restWorldTransforms(skeleton))
            mRest.push_back(t.translation);
    }

    SkinnedMesh build()
    {
        addTorso();
        addHead();
        for (const char *side : {"Left", "Right"}) {
            addArm(side);
            addLeg(side);
        }
        return mBuilder.take("mannequin");
    }

private:
    int joint(const std::string &name) const { return mSkeleton.find(name); }
    Vec3 at(const std::string &name) const { return mRest[joint(name)]; }

    void addBall(const std::string &name, double radius)
    {
        const Vec3 c = at(name);
        const int j = joint(name);
        // A ball turns about its own centre, so it stays round when it follows its joint rigidly.
        mBuilder.addSurface(
            [=](double v, double u) { return Vec3(c + radius * superellipsoidPoint(v, u, 2)); }, kRings,
            kSegments, kJointWood,
            [j](const Vec3 &) {
                return Influences{{j, 1.0}};
            });
    }

    /** A spindle from joint `from` to joint `to`, blended with the neighbours near both ends. */
    void addSegment(const std::string &from, const std::string &to, double r0, double r1, double blend)
    {
        const Vec3 a = at(from), b = at(to);
        const double length = (b - a).norm();
        const Mat3 f = frameAlong(b - a);
        const int j = joint(from), parent = mSkeleton.parents[j], child = joint(to);
        auto surface = [=](double v, double u) {
            const double along = length * (1 - std::cos(M_PI * v)) / 2;
            const double r = (r0 + (r1 - r0) * along / length) * std::pow(std::sin(M_PI * v), 0.45);
            const double theta = 2 * M_PI * u;
            return Vec3(a + f.col(1) * along + r * (std::cos(theta) * f.col(0) + std::sin(theta) * f.col(2)));
        };
        auto weights = [=](const Vec3 &p) {
            const double t = (p - a).dot(f.col(1)) / length;
            // Half-and-half at the joint centre, fading to the segment's own joint over `blend`.
            const double wp = parent >= 0 ? 0.5 * (1 - smoothstep(0, blend, t)) : 0.0;
            const double wc = 0.5 * smoothstep(1 - blend, 1, t);
            return Influences{{j, 1 - wp - wc}, {parent, wp}, {child, wc}};
        };
        mBuilder.addSurface(surface, kRings * 2, kSegments, kWood, weights);
    }

    /** A rounded block: superellipsoid in `frame`, half extents `radii`, with an optional taper. */
    void addBlock(const Vec3 &centre, const Mat3 &frame, const Vec3 &radii, double exponent,
                  const std::function<Vec3(const Vec3 &)> &deform, const WeightFunction &weights,
                  const Vec3f &color = kWood)
    {
        auto surface = [=](double v, double u) {
            const Vec3 local = superellipsoidPoint(v, u, exponent).cwiseProduct(radii);
            return deform(Vec3(centre + frame * local));
        };
        mBuilder.addSurface(surface, kRings, kSegments, color, weights);
    }

    void addTorso();
    void addHead();
    void addArm(const std::string &side);
    void addLeg(const std::string &side);

    const Skeleton &mSkeleton;
    std::vector<Vec3> mRest;
    MeshBuilder mBuilder;
};

const auto kNoDeform = [](const Vec3 &p) { return p; };

void MannequinBody::addTorso()
{
    const int hips = joint("Hips"), spine = joint("Spine"), chest = joint("Spine1");
    // Pelvis block: y 0.86..1.04, blending into the abdomen at its top.
    addBlock({0, 0.95, 0}, Mat3::Identity(), {0.155, 0.09, 0.10}, 3, kNoDeform, [=](const Vec3 &p) {
        const double ws = 0.5 * smoothstep(0.98, 1.04, p.y());
        return Influences{{hips, 1 - ws}, {spine, ws}};
    });
    addBall("Spine", 0.095);
    addSegment("Spine", "Spine1", 0.105, 0.115, 0.35);
    // Chest block: y 1.22..1.46, wider at the shoulders than at the waist.
    const auto taper = [](const Vec3 &p) {
        const double k = 0.84 + 0.16 * smoothstep(1.22, 1.46, p.y());
        return Vec3(p.x() * k, p.y(), p.z());
    };
    addBlock({0, 1.34, 0}, Mat3::Identity(), {0.165, 0.12, 0.10}, 3, taper, [=](const Vec3 &p) {
        const double ws = 0.5 * (1 - smoothstep(1.22, 1.28, p.y()));
        return Influences{{chest, 1 - ws}, {spine, ws}};
    });
}

void MannequinBody::addHead()
{
    addBall("Neck", 0.05);
    addSegment("Neck", "Head", 0.045, 0.04, 0.3);
    const int head = joint("Head"), neck = joint("Neck");
    const Vec3 top = at("HeadTop_End");
    const double halfHeight = 0.105, chin = top.y() - 2 * halfHeight, headY = at("Head").y();
    // Egg: narrower at the chin than at the crown; its crown is the head-top end site.
    const auto egg = [=](const Vec3 &p) {
        const double yn = (p.y() - (top.y() - halfHeight)) / halfHeight;
        const double k = 1 + 0.12 * yn;
        return Vec3(p.x() * k, p.y(), p.z() * k);
    };
    addBlock({0, top.y() - halfHeight, 0.01}, Mat3::Identity(), {0.078, halfHeight, 0.092}, 2, egg,
             [=](const Vec3 &p) {
                 const double wn = 0.5 * (1 - smoothstep(chin, headY + 0.01, p.y()));
                 return Influences{{head, 1 - wn}, {neck, wn}};
             });
}

void MannequinBody::addArm(const std::string &side)
{
    addBall(side + "Arm", 0.055);
    addSegment(side + "Arm", side + "ForeArm", 0.048, 0.036, 0.25);
    addBall(side + "ForeArm", 0.037);
    addSegment(side + "ForeArm", side + "Hand", 0.036, 0.027, 0.25);
    addBall(side + "Hand", 0.029);
    // Paddle hand: flat across the arm's swing plane, wide along Z.
    const Vec3 wrist = at(side + "Hand"), tip = at(side + "Hand_End");
    const Vec3 dir = (tip - wrist).normalized();
    Mat3 frame;
    frame << dir.cross(Vec3::UnitZ()), dir, Vec3::UnitZ();
    const double halfLength = (tip - wrist).norm() / 2;
    const int hand = joint(side + "Hand"), forearm = joint(side + "ForeArm");
    addBlock(wrist + dir * halfLength, frame, {0.016, halfLength, 0.042}, 3, kNoDeform, [=](const Vec3 &p) {
        const double wf = 0.5 * (1 - smoothstep(0, 0.3 * halfLength, (p - wrist).dot(dir)));
        return Influences{{hand, 1 - wf}, {forearm, wf}};
    });
}

void MannequinBody::addLeg(const std::string &side)
{
    addBall(side + "UpLeg", 0.072);
    addSegment(side + "UpLeg", side + "Leg", 0.072, 0.05, 0.2);
    addBall(side + "Leg", 0.05);
    addSegment(side + "Leg", side + "Foot", 0.05, 0.035, 0.2);
    addBall(side + "Foot", 0.037);
    const Vec3 ankle = at(side + "Foot"), ball = at(side + "ToeBase"), toe = at(side + "Toe_End");
    const int foot = joint(side + "Foot"), toes = joint(side + "ToeBase");
    // Wedges: local y runs across the foot (the poles are its sides), x along it, z up.
    Mat3 frame;
    frame << Vec3::UnitZ(), Vec3::UnitX(), Vec3::UnitY();
    const double heelZ = -0.06, ballZ = ball.z() + 0.01, toeZ = toe.z() + 0.005;
    const auto wedge = [](double z0, double z1, double h0, double h1) {
        return [=](const Vec3 &p) { // sole stays on the floor, the top slopes from h0 to h1
            const double t = std::clamp((p.z() - z0) / (z1 - z0), 0.0, 1.0);
            return Vec3(p.x(), p.y() * (h0 + (h1 - h0) * t) / h0, p.z());
        };
    };
    const double heelH = 0.10, ballH = 0.045;
    addBlock({ankle.x(), heelH / 2, (heelZ + ballZ) / 2}, frame, {(ballZ - heelZ) / 2, 0.045, heelH / 2}, 4,
             wedge(heelZ, ballZ, heelH, ballH), [=](const Vec3 &p) {
                 const double wt = 0.5 * smoothstep(ballZ - 0.04, ballZ, p.z());
                 return Influences{{foot, 1 - wt}, {toes, wt}};
             });
    const double toeStart = ball.z() - 0.01;
    addBlock({ankle.x(), ballH / 2, (toeStart + toeZ) / 2}, frame, {(toeZ - toeStart) / 2, 0.043, ballH / 2},
             4, wedge(toeStart, toeZ, ballH, 0.03), [=](const Vec3 &p) {
                 const double wf = 0.5 * (1 - smoothstep(toeStart, toeStart + 0.03, p.z()));
                 return Influences{{toes, 1 - wf}, {foot, wf}};
             });
}

} // namespace

SkinnedMesh mannequinMesh(const Skeleton &skeleton)
{
    return MannequinBody(skeleton).build();
}

} // namespace linea
