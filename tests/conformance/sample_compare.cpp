#include "sample_compare.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace kinema::conformance {

namespace {
double angleDegrees(const nlohmann::json& a, const nlohmann::json& b)
{
    double d = 0, na = 0, nb = 0;
    for (int i = 0; i < 4; ++i) {
        d += a[i].get<double>() * b[i].get<double>();
        na += a[i].get<double>() * a[i].get<double>();
        nb += b[i].get<double>() * b[i].get<double>();
    }
    const double c = std::min(1.0, std::abs(d) / std::sqrt(na * nb));
    // For tiny angles acos loses precision; the chord gives it back.
    double chord = 0;
    const double sign = d < 0 ? -1 : 1;
    for (int i = 0; i < 4; ++i) {
        const double x = a[i].get<double>() / std::sqrt(na) - sign * b[i].get<double>() / std::sqrt(nb);
        chord += x * x;
    }
    const double angle = c > 0.9 ? 4 * std::asin(std::min(1.0, std::sqrt(chord) / 2)) : 2 * std::acos(c);
    return angle * 180 / 3.14159265358979323846;
}
}  // namespace

SampleDiff compareSamples(const nlohmann::json& kinema, const nlohmann::json& three, const SampleTolerance& tol)
{
    SampleDiff diff;
    auto failure = [&](const std::string& what) {
        if (diff.failures.size() < 8) diff.failures.push_back(what);
    };
    std::map<std::string, const nlohmann::json*> threeClips;
    for (const auto& c : three["clips"]) threeClips[c["name"].get<std::string>()] = &c;
    if (kinema["clips"].size() != three["clips"].size())
        failure("Kinema has " + std::to_string(kinema["clips"].size()) + " clips, three.js " + std::to_string(three["clips"].size()));
    for (const auto& kc : kinema["clips"]) {
        const std::string name = kc["name"].get<std::string>();
        auto it = threeClips.find(name);
        if (it == threeClips.end()) {
            failure("clip \"" + name + "\" is missing in three.js");
            continue;
        }
        const nlohmann::json& tc = *it->second;
        std::map<int, const nlohmann::json*> threeNodes;
        for (const auto& n : tc["nodes"]) threeNodes[n["index"].get<int>()] = &n;
        const auto& times = kc["times"];
        for (const auto& kn : kc["nodes"]) {
            const int index = kn["index"].get<int>();
            auto nt = threeNodes.find(index);
            if (nt == threeNodes.end()) {
                failure("clip \"" + name + "\": node " + std::to_string(index) + " is not animated in three.js");
                continue;
            }
            const nlohmann::json& tn = *nt->second;
            for (std::size_t i = 0; i < times.size(); ++i) {
                const std::string at = "clip \"" + name + "\", node " + std::to_string(index) + ", t=" + std::to_string(times[i].get<double>());
                for (const char* key : {"translation", "scale"})
                    for (int c = 0; c < 3; ++c) {
                        const double d = std::abs(kn[key][i][c].get<double>() - tn[key][i][c].get<double>());
                        diff.units = std::max(diff.units, d);
                        ++diff.compared;
                        if (d > tol.units) failure(at + ": " + key + "[" + std::to_string(c) + "] Kinema " + kn[key][i][c].dump() + ", three.js " + tn[key][i][c].dump());
                    }
                const double a = angleDegrees(kn["rotation"][i], tn["rotation"][i]);
                diff.degrees = std::max(diff.degrees, a);
                ++diff.compared;
                if (a > tol.degrees) failure(at + ": rotation Kinema " + kn["rotation"][i].dump() + ", three.js " + tn["rotation"][i].dump() + " (" + std::to_string(a) + " deg)");
                if (kn.contains("weights") && tn.contains("weights")) {
                    const auto& kw = kn["weights"][i];
                    const auto& tw = tn["weights"][i];
                    if (kw.size() != tw.size()) failure(at + ": weights count differs");
                    for (std::size_t w = 0; w < std::min(kw.size(), tw.size()); ++w) {
                        const double d = std::abs(kw[w].get<double>() - tw[w].get<double>());
                        diff.units = std::max(diff.units, d);
                        ++diff.compared;
                        if (d > tol.units) failure(at + ": weight " + std::to_string(w) + " Kinema " + kw[w].dump() + ", three.js " + tw[w].dump());
                    }
                } else if (kn.contains("weights") != tn.contains("weights")) {
                    failure(at + ": weights on one side only");
                }
            }
        }
    }
    return diff;
}

}  // namespace kinema::conformance
