// linea-cli bench, rigs section (issue 26): the accuracy figures rig by rig over the zoo (the
// bench's rigs, generated humanoids, Blender's Rigify metarigs when made), and the worst rig's.
#include "cli/bench.h"

#include "eval/accuracy.h"
#include "eval/rigzoo.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

namespace linea::cli {

namespace {

struct ZooEntry {
    std::string name;
    Character character;
    bool heldOut = false; ///< never looked at while choosing a rule or a constant
};

std::string modelsDir()
{
    if (const char *env = std::getenv("LINEA_ASSIMP_MODELS"))
        return env;
    return "/usr/share/assimp/models";
}

/** Rig files: assimp-testmodels' mocap rigs, and what Blender made in LINEA_RIGZOO_DIR. */
void addFiles(std::vector<ZooEntry> &rigs, nlohmann::ordered_json &out)
{
    struct File {
        std::string name, path;
        bool heldOut;
    };
    std::vector<File> files{{"cmu_01_01", modelsDir() + "/BVH/01_01.bvh", false},
                            {"boxing_toes", modelsDir() + "/BVH/Boxing_Toes.bvh", false}};
    if (const char *dir = std::getenv("LINEA_RIGZOO_DIR")) {
        // The FBX files were looked at while the line ends were built; the .glb ones were not.
        for (const char *rig : {"rigify_human", "rigify_basic_human"}) {
            files.push_back({std::string(rig) + "_fbx", std::string(dir) + "/" + rig + ".fbx", false});
            files.push_back({std::string(rig) + "_glb", std::string(dir) + "/" + rig + ".glb", true});
        }
    }
    std::string missing;
    for (const File &f : files) {
        if (!std::filesystem::exists(f.path)) {
            missing += (missing.empty() ? "" : ", ") + f.path;
            continue;
        }
        auto c = loadCharacter(f.path, {});
        if (c && c->humanoid)
            rigs.push_back({f.name, std::move(c.value()), f.heldOut});
        else
            missing +=
                (missing.empty() ? "" : ", ") + f.path + (c ? " (no humanoid found)" : ": " + c.message());
    }
    if (!missing.empty())
        out["rigs_note"] = "not measured on: " + missing;
}

std::vector<ZooEntry> zooRigs(nlohmann::ordered_json &out)
{
    std::vector<ZooEntry> rigs;
    rigs.push_back({"mannequin", makeMannequin(), false});
    addFiles(rigs, out);
    for (ZooRig &z : makeRigZoo())
        rigs.push_back({z.name, std::move(z.character), z.heldOut});
    return rigs;
}

struct RigFigures {
    std::string name;
    bool heldOut = false;
    AccuracySummary fixed, chosen, reference;
};

enum class Set { All, Tuned, HeldOut };

/** The worst value of one figure over rigs (largest, or smallest when `lowerIsWorse`), and its rig. */
template <typename Get>
void putWorst(nlohmann::ordered_json &out, const std::string &key, const std::vector<RigFigures> &rigs,
              Set set, Get get, bool lowerIsWorse = false)
{
    const RigFigures *worst = nullptr;
    for (const RigFigures &r : rigs) {
        if ((set == Set::Tuned && r.heldOut) || (set == Set::HeldOut && !r.heldOut))
            continue;
        if (!worst || (lowerIsWorse ? get(r) < get(*worst) : get(r) > get(*worst)))
            worst = &r;
    }
    if (!worst)
        return;
    out[key] = get(*worst);
    out[key + "_rig"] = worst->name;
}

void putWorstSet(nlohmann::ordered_json &out, const std::string &prefix, const std::vector<RigFigures> &rigs,
                 Set heldOut)
{
    putWorst(out, prefix + "err_median", rigs, heldOut,
             [](const RigFigures &r) { return r.fixed.errMedian; });
    putWorst(out, prefix + "err_p90", rigs, heldOut, [](const RigFigures &r) { return r.fixed.errP90; });
    putWorst(out, prefix + "tangent_excess", rigs, heldOut,
             [](const RigFigures &r) { return r.fixed.tangentExcess; });
    putWorst(out, prefix + "detail_err", rigs, heldOut,
             [](const RigFigures &r) { return r.fixed.detailError; });
    putWorst(
        out, prefix + "auto_right", rigs, heldOut, [](const RigFigures &r) { return r.chosen.autoRight; },
        true);
    // Issue 12's "never worse than the rest pose" is the solve of the line drawn (Auto's wrong
    // choices are Auto right's to count); Auto's own count beside it.
    putWorst(out, prefix + "worse_than_rest", rigs, heldOut,
             [](const RigFigures &r) { return double(r.fixed.worseThanRest); });
    putWorst(out, prefix + "worse_than_rest_auto", rigs, heldOut,
             [](const RigFigures &r) { return double(r.chosen.worseThanRest); });
    putWorst(out, prefix + "solve_fixed_ms", rigs, heldOut,
             [](const RigFigures &r) { return r.fixed.msMedian; });
    putWorst(out, prefix + "solve_auto_ms", rigs, heldOut,
             [](const RigFigures &r) { return r.chosen.msMedian; });
    putWorst(out, prefix + "ref_err_median", rigs, heldOut,
             [](const RigFigures &r) { return r.reference.errMedian; });
    putWorst(out, prefix + "ref_err_p90", rigs, heldOut,
             [](const RigFigures &r) { return r.reference.errP90; });
}

} // namespace

void benchRigs(const BenchOptions &options, nlohmann::ordered_json &out)
{
    std::vector<ZooEntry> rigs = zooRigs(out);
    const int perRig = options.quick ? 6 : std::max(10, options.cases / 5);
    // Problem (1)'s figures, as issue 12's: both solvers without the floor and contacts.
    SolveOptions paper, reference = SolveOptions::reference();
    paper.floor = reference.floor = false;
    paper.jointLimits = reference.jointLimits = false; // the bends' knees go either way
    
    std::vector<RigFigures> figures;
    std::vector<CaseFigures> allDetail;
    std::vector<BendCase> allCases;
    nlohmann::ordered_json perRigJson = nlohmann::ordered_json::object();
    for (size_t r = 0; r < rigs.size(); ++r) {
        const Character &ch = rigs[r].character;
        const auto cases = makeBendCases(ch, perRig, 2626u + unsigned(r));
        StrokeSolver solver(paper), plain(reference);
        const auto fixed = solveCases(solver, ch, cases, false);
        const auto chosen = solveCases(solver, ch, cases, true);
        const auto ref = solveCases(plain, ch, cases, false);
        RigFigures f{rigs[r].name, rigs[r].heldOut, summarise(cases, fixed), summarise(cases, chosen),
                     summarise(cases, ref)};
        allCases.insert(allCases.end(), cases.begin(), cases.end());
        allDetail.insert(allDetail.end(), fixed.begin(), fixed.end());
        nlohmann::ordered_json j;
        j["joints"] = ch.skeleton.size();
        j["held_out"] = f.heldOut;
        j["cases"] = f.fixed.cases;
        j["err_median"] = f.fixed.errMedian;
        j["err_p90"] = f.fixed.errP90;
        j["err_scaled_median"] = f.fixed.errScaledMedian;
        j["tangent_excess"] = f.fixed.tangentExcess;
        j["detail_err"] = f.fixed.detailError;
        j["adherence_median"] = f.fixed.adherenceMedian;
        j["auto_right"] = f.chosen.autoRight;
        j["worse_than_rest"] = f.fixed.worseThanRest;
        j["worse_than_rest_auto"] = f.chosen.worseThanRest;
        j["solve_fixed_ms"] = f.fixed.msMedian;
        j["solve_auto_ms"] = f.chosen.msMedian;
        j["ref_err_median"] = f.reference.errMedian;
        j["ref_err_p90"] = f.reference.errP90;
        j["ref_detail_err"] = f.reference.detailError;
        perRigJson[f.name] = j;
        if (options.verbose)
            std::cerr << f.name << (f.heldOut ? " (held out)" : "") << ", " << ch.skeleton.size()
                      << " joints: err " << 100 * f.fixed.errMedian << " % / p90 " << 100 * f.fixed.errP90
                      << " %, tangent " << f.fixed.tangentExcess << " deg, detail "
                      << 100 * f.fixed.detailError << " %, auto right " << 100 * f.chosen.autoRight
                      << " %, worse " << f.fixed.worseThanRest << " / " << f.chosen.worseThanRest << ", "
                      << f.fixed.msMedian << " / " << f.chosen.msMedian << " ms; reference "
                      << 100 * f.reference.errMedian << " / " << 100 * f.reference.errP90 << " %\n";
        figures.push_back(std::move(f));
    }
    out["rigs_count"] = int(rigs.size());
    out["rigs_cases_per_rig"] = perRig;
    out["acc_detail_err"] = summarise(allCases, allDetail).detailError;
    putWorstSet(out, "acc_worst_", figures, Set::All);
    putWorstSet(out, "acc_tuned_worst_", figures, Set::Tuned);
    putWorstSet(out, "acc_heldout_worst_", figures, Set::HeldOut);
    out["rigs"] = perRigJson;
}

} // namespace linea::cli
