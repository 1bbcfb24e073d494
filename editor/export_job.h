#pragma once
// What the Export dialog asks for, and doing it: the same exports as `kinema-cli export`
// and `kinema-cli bake` (io/gltf_export.h, io/three_json_export.h, io/three_recipe.h,
// graph/bake.h), with the same report text. No widgets: it runs on a worker thread.
#include <QString>

#include <atomic>
#include <string>
#include <vector>

#include "graph/bake.h"
#include "io/gltf_export.h"

namespace kinema::editor {

enum class ExportFormat : unsigned char { Glb, Gltf, ThreeJson, ThreeRecipe };

struct ExportRequest {
    ExportFormat format = ExportFormat::Glb;
    gltf::ExportMode mode = gltf::ExportMode::Cubic;  // ThreeJson: Linear or Step
    double fps = 30;                // Linear sampling rate
    double toleranceDegrees = 0.01;  // Cubic: Euler -> quaternion fit
    std::vector<std::string> clips;  // the clips to export by name; empty: all
    std::string graph;               // not empty: bake this graph (glTF, three.js JSON) or write its recipe
    BakeOptions bake;                // for a baked graph
    int subdivideLevel = 0;          // glTF: cages (or with subdivideAll every mesh) refined to this level
    bool subdivideAll = false;
    QString output;
};

struct ExportOutcome {
    std::string report;  // what the CLI prints
    std::vector<std::string> warnings;
};

// The document that is exported: `doc` with only the chosen clips, or with the graph baked
// into the only clip (its bake deviation is added to the report). Throws std::runtime_error
// naming the clip or graph when there is no such one.
Document exportedDocument(const Document& doc, const ExportRequest& request, std::string* bakeReport = nullptr);

// Writes the export. Files go to a temporary folder beside the output first and are moved
// into place only at the end and only when `cancelled` is still false, so a cancelled or
// failed export leaves the output folder as it was. Throws std::runtime_error with a
// message naming the file and the object.
ExportOutcome runExport(const Document& doc, const ExportRequest& request, const std::atomic<bool>& cancelled);

}  // namespace kinema::editor
