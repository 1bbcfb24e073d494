#pragma once
// three.js PropertyBinding.parseTrackName (r187), for reading AnimationClip JSON:
//   [directory/]nodeName[.objectName[objectIndex]].propertyName[propertyIndex]
// with the same regular expression (reserved characters [ ] . : /, the node name may
// hold dots) and the same allowlist rule: when the node name has a dot and the part
// after its last dot is "material", "materials", "bones" or "map", that part is the
// object name ("arm.bones" + "[hand].quaternion" parses as bones[hand]).
#include <optional>
#include <string>
#include <string_view>

namespace kinema::detail {

struct ThreeTrackName {
    std::optional<std::string> nodeName;  // absent: the mixer's root
    std::optional<std::string> objectName;
    std::optional<std::string> objectIndex;
    std::string propertyName;
    std::optional<std::string> propertyIndex;
    bool operator==(const ThreeTrackName&) const = default;
};

// Empty where three.js throws "Cannot parse trackName". Names longer than 4096
// characters are refused here too (std::regex recurses per character).
std::optional<ThreeTrackName> parseThreeTrackName(std::string_view name);

}  // namespace kinema::detail
