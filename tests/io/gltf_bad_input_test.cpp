// Every file of the Khronos glTF-Validator's own test suite (shared/assets/
// gltf-validator-tests, with the validator's report beside each) either imports, with
// warnings, or is refused with a message; none crashes or hangs. This executable is built
// with AddressSanitizer and UBSan over model/ and io/. Where the validator reports an
// error, Kinema must refuse the file or warn about the same object.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <regex>
#include <set>

#include "io/gltf_import.h"

namespace kinema {
namespace {

namespace fs = std::filesystem;

const fs::path kSuite = fs::path(KINEMA_SHARED_DIR) / "assets" / "gltf-validator-tests";

std::vector<std::string> suiteFiles()
{
    std::vector<std::string> files;
    if (!fs::exists(kSuite)) return files;
    for (const auto& e : fs::recursive_directory_iterator(kSuite)) {
        const std::string p = e.path().string();
        if (e.is_regular_file() && (e.path().extension() == ".gltf" || e.path().extension() == ".glb") && fs::exists(p + ".report.json"))
            files.push_back(fs::relative(e.path(), kSuite).string());
    }
    std::sort(files.begin(), files.end());
    return files;
}

// A JSON pointer of the validator ("/meshes/4/primitives/1/attributes") as the object
// Kinema names: the top-level entity ("meshes[4]"), or the collection for "/meshes".
std::string objectOf(const std::string& pointer)
{
    static const std::regex entity("^/([A-Za-z]+)/([0-9]+)");
    static const std::regex collection("^/([A-Za-z]+)$");
    std::smatch m;
    if (pointer.rfind("/extensions", 0) == 0) {  // lists of names: the list is the object
        static const std::regex list("^/(extensions[A-Za-z]*)");
        if (std::regex_search(pointer, m, list)) return m[1].str();
    }
    if (std::regex_search(pointer, m, entity)) return m[1].str() + "[" + m[2].str() + "]";
    if (std::regex_search(pointer, m, collection)) return m[1].str();
    static const std::regex nested("^/([A-Za-z]+)/");
    if (std::regex_search(pointer, m, nested)) return m[1].str();
    return "";
}

// Kinema's messages say "accessor 3" inside sentences; name objects one way for matching.
std::string normalise(std::string text)
{
    static const std::pair<std::regex, const char*> forms[] = {
        {std::regex("input accessor ([0-9]+)"), "accessors[$1]"}, {std::regex("output accessor ([0-9]+)"), "accessors[$1]"},
        {std::regex("\\baccessor ([0-9]+)"), "accessors[$1]"},    {std::regex("\\bbufferView ([0-9]+)"), "bufferViews[$1]"},
        {std::regex("\\bbuffer ([0-9]+)"), "buffers[$1]"},        {std::regex("\\bnode ([0-9]+)"), "nodes[$1]"},
    };
    for (const auto& [re, to] : forms) text = std::regex_replace(text, re, to);
    return text;
}

// Validator rules about content Kinema keeps unchanged and never reads: vertex data,
// skinning data and image bytes. Kinema does not check these (docs/IMPORT.md); the
// validator does, and three.js does not need them to play an animation.
const std::set<std::string> kNotChecked = {
    "MESH_PRIMITIVE_TOO_FEW_TEXCOORDS", "MESH_PRIMITIVE_POSITION_ACCESSOR_WITHOUT_BOUNDS", "MESH_PRIMITIVE_UNEQUAL_ACCESSOR_COUNT",
    "MESH_PRIMITIVE_MORPH_TARGET_INVALID_ATTRIBUTE_COUNT", "MESH_PRIMITIVE_JOINTS_WEIGHTS_MISMATCH",
    "MESH_PRIMITIVE_ATTRIBUTES_ACCESSOR_UNSIGNED_INT", "MESH_PRIMITIVE_ATTRIBUTES_ACCESSOR_INVALID_FORMAT",
    "ACCESSOR_INVALID_IBM", "ACCESSOR_WEIGHTS_NON_NORMALIZED", "ACCESSOR_VECTOR3_NON_UNIT", "ACCESSOR_NON_CLAMPED",
    "ACCESSOR_WEIGHTS_NEGATIVE", "ACCESSOR_JOINTS_INDEX_OOB", "ACCESSOR_JOINTS_INDEX_DUPLICATE", "ACCESSOR_INVALID_SIGN",
    "ACCESSOR_INDEX_PRIMITIVE_RESTART", "ACCESSOR_INDEX_OOB", "INVALID_IBM_ACCESSOR_COUNT", "SKIN_IBM_INVALID_FORMAT",
    "SKIN_SKELETON_INVALID", "SKIN_NO_COMMON_ROOT", "NODE_SKIN_WITH_NON_SKINNED_MESH", "NODE_SKIN_NO_SCENE",
    "IMAGE_UNEXPECTED_EOS", "IMAGE_DATA_INVALID"};

class ValidatorSuite : public ::testing::TestWithParam<std::string> {};

TEST(ValidatorSuiteFiles, AreThere) { EXPECT_GT(suiteFiles().size(), 200u) << "expected the validator's test files in " << kSuite; }

TEST_P(ValidatorSuite, RefusesOrWarnsWhereTheValidatorReportsAnError)
{
    const fs::path file = kSuite / GetParam();
    std::ifstream in(file.string() + ".report.json");
    const nlohmann::json report = nlohmann::json::parse(in);

    bool refused = false;
    std::string said;
    try {
        const GltfImport imported = importGltf(file.string());
        for (const auto& w : imported.warnings) said += normalise(w) + "\n";
        // What was imported is consistent: every track's node exists, every clip has a name.
        for (const auto& clip : imported.doc.clips) {
            EXPECT_FALSE(clip->name.empty());
            for (const auto& t : clip->tracks) EXPECT_GE(imported.doc.scene->indexOf(t->node), 0);
        }
    } catch (const ImportError& e) {
        refused = true;
        said = normalise(e.what());
        // A refusal names the file and says why.
        EXPECT_EQ(said.rfind(normalise(file.string()) + ": ", 0), 0u) << said;
        EXPECT_GT(said.size(), file.string().size() + 4) << said;
    }
    if (refused) return;
    for (const auto& m : report["issues"]["messages"]) {
        if (m["severity"].get<int>() != 0 || kNotChecked.count(m["code"].get<std::string>())) continue;
        const std::string pointer = m.value("pointer", "");
        const std::string object = objectOf(pointer);
        EXPECT_NE(said.find(object), std::string::npos)
            << "the validator reports " << m["code"].get<std::string>() << " at " << pointer << " (" << m["message"].get<std::string>()
            << "); Kinema imported the file without naming " << (object.empty() ? "the file" : object) << ". Kinema said:\n"
            << said;
    }
}

INSTANTIATE_TEST_SUITE_P(Khronos, ValidatorSuite, ::testing::ValuesIn(suiteFiles()), [](const auto& param) {
    std::string name = param.param;
    for (char& c : name)
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
    return name;
});

}  // namespace
}  // namespace kinema
