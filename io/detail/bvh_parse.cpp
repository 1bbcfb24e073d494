#include "io/detail/bvh_parse.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>

#include "io/detail/utf8.h"
#include "io/gltf_import.h"

namespace kinema::detail {

namespace {

std::vector<std::string_view> words(std::string_view line)
{
    std::vector<std::string_view> out;
    std::size_t i = 0;
    while (i < line.size()) {
        while (i < line.size() && std::isspace(static_cast<unsigned char>(line[i]))) ++i;
        const std::size_t start = i;
        while (i < line.size() && !std::isspace(static_cast<unsigned char>(line[i]))) ++i;
        if (i > start) out.push_back(line.substr(start, i - start));
    }
    return out;
}

bool iequals(std::string_view a, std::string_view b)
{
    return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
               return std::tolower(static_cast<unsigned char>(x)) == std::tolower(static_cast<unsigned char>(y));
           });
}

class Reader {
public:
    Reader(std::string_view text, const std::string& name) : text_(text), name_(name) {}

    [[noreturn]] void fail(std::size_t line, const std::string& what) const
    {
        // The words quoted from the file may not be UTF-8; the message goes into JSON reports.
        throw ImportError(name_ + ": line " + std::to_string(line) + ": " + validUtf8(what));
    }
    const std::string& source() const { return name_; }

    // The next line with something on it; false at the end of the file.
    bool next(std::vector<std::string_view>& out)
    {
        while (pos_ < text_.size()) {
            std::size_t end = text_.find('\n', pos_);
            if (end == std::string_view::npos) end = text_.size();
            const std::string_view line = text_.substr(pos_, end - pos_);
            pos_ = end + 1;
            ++line_;
            out = words(line);
            if (!out.empty()) return true;
        }
        ++line_;
        return false;
    }
    std::vector<std::string_view> need(const char* what)
    {
        std::vector<std::string_view> w;
        if (!next(w)) fail(line_, "the file ends where " + std::string(what) + " should be");
        return w;
    }
    std::size_t line() const { return line_; }

    double number(std::string_view word, const std::string& what) const
    {
        double v = 0;
        const char* first = word.data();
        if (!word.empty() && word[0] == '+') ++first;
        const auto [ptr, ec] = std::from_chars(first, word.data() + word.size(), v);
        if (ec != std::errc() || ptr != word.data() + word.size() || !std::isfinite(v))
            fail(line_, what + ": \"" + std::string(word) + "\" is not a number");
        return v;
    }

private:
    std::string_view text_;
    const std::string& name_;
    std::size_t pos_ = 0, line_ = 0;
};

BvhChannel channel(const Reader& r, std::string_view word)
{
    static const char* const names[] = {"Xposition", "Yposition", "Zposition", "Xrotation", "Yrotation", "Zrotation"};
    for (int i = 0; i < 6; ++i)
        if (iequals(word, names[i])) return {i >= 3, i % 3};
    r.fail(r.line(), "unknown channel \"" + std::string(word) + "\" (BVH has Xposition, Yposition, Zposition, Xrotation, Yrotation, Zrotation)");
}

// One ROOT / JOINT / End Site header line (its "{" may end it or follow on the next line).
void header(Reader& r, const std::vector<std::string_view>& w, BvhFile& file, int parent)
{
    BvhJoint j;
    j.parent = parent;
    j.line = r.line();
    std::size_t nameEnd = w.size();
    bool brace = false;
    if (w.back() == "{") {
        brace = true;
        --nameEnd;
    }
    if (iequals(w[0], "End")) {
        if (w.size() < 2 || !iequals(w[1], "Site")) r.fail(r.line(), "\"End\" without \"Site\"");
        if (parent < 0) r.fail(r.line(), "an End Site outside a joint");
        j.endSite = true;
    } else {
        if (nameEnd < 2) r.fail(r.line(), std::string(w[0]) + " without a name");
        std::string name(w[1]);
        for (std::size_t i = 2; i < nameEnd; ++i) name += " " + std::string(w[i]);  // names with spaces, kept whole
        bool changed = false;
        j.name = validUtf8(name, &changed);
        if (changed)
            file.warnings.push_back(r.source() + ": line " + std::to_string(r.line()) + ": the name \"" + j.name +
                                    "\" is not UTF-8 text; its other bytes are read as U+FFFD, as three.js's loader reads them");
    }
    if (!brace) {
        const auto b = r.need("\"{\"");
        if (b.size() != 1 || b[0] != "{") r.fail(r.line(), "expected \"{\" after " + std::string(w[0]));
    }
    const auto o = r.need("OFFSET");
    if (o[0] != "OFFSET" || o.size() != 4) r.fail(r.line(), "expected OFFSET x y z");
    for (int i = 0; i < 3; ++i) j.offset[i] = r.number(o[static_cast<std::size_t>(i) + 1], "OFFSET");
    if (!j.endSite) {
        const auto c = r.need("CHANNELS");
        if (c[0] != "CHANNELS" || c.size() < 2) r.fail(r.line(), "expected CHANNELS n ...");
        const double n = r.number(c[1], "CHANNELS count");
        if (n < 0 || n != std::floor(n) || n + 2 != static_cast<double>(c.size()))
            r.fail(r.line(), "CHANNELS says " + std::string(c[1]) + " channels and names " + std::to_string(c.size() - 2));
        for (std::size_t i = 2; i < c.size(); ++i) j.channels.push_back(channel(r, c[i]));
        j.firstChannel = file.channelCount;
        file.channelCount += j.channels.size();
    }
    file.joints.push_back(std::move(j));
}

}  // namespace

BvhFile parseBvh(std::string_view text, const std::string& name)
{
    Reader r(text, name);
    BvhFile file;
    std::vector<std::string_view> w;
    if (!r.next(w) || !iequals(w[0], "HIERARCHY")) r.fail(r.line(), "expected HIERARCHY");
    w = r.need("ROOT");
    if (!iequals(w[0], "ROOT")) r.fail(r.line(), "expected ROOT");
    header(r, w, file, -1);
    // The joints whose blocks are open, innermost last.
    std::vector<int> open{0};
    while (!open.empty()) {
        w = r.need("\"}\"");
        if (w.size() == 1 && w[0] == "}") {
            open.pop_back();
            continue;
        }
        if (file.joints[static_cast<std::size_t>(open.back())].endSite) r.fail(r.line(), "an End Site holds nothing but OFFSET");
        if (!iequals(w[0], "JOINT") && !iequals(w[0], "End")) r.fail(r.line(), "expected JOINT, End Site or \"}\", not \"" + std::string(w[0]) + "\"");
        header(r, w, file, open.back());
        open.push_back(static_cast<int>(file.joints.size() - 1));
    }
    if (!r.next(w)) r.fail(r.line(), "the file ends before MOTION");
    if (iequals(w[0], "ROOT")) r.fail(r.line(), "a second ROOT: Kinema reads one skeleton per file");
    if (!iequals(w[0], "MOTION")) r.fail(r.line(), "expected MOTION");
    w = r.need("Frames:");
    if (w.size() != 2 || !iequals(w[0], "Frames:")) r.fail(r.line(), "expected \"Frames: N\"");
    const double claimed = r.number(w[1], "Frames");
    if (claimed < 1 || claimed != std::floor(claimed)) r.fail(r.line(), "Frames: " + std::string(w[1]) + " is not a whole number of at least 1");
    // As the file wrote it: a claim past long long's range has no cast (fuzz_bvh found
    // "Frames: 2.2e123", whose cast for the message was undefined).
    const std::string claimedText(w[1]);
    w = r.need("Frame Time:");
    if (w.size() != 3 || !iequals(w[0], "Frame") || !iequals(w[1], "Time:")) r.fail(r.line(), "expected \"Frame Time: seconds\"");
    file.frameTime = r.number(w[2], "Frame Time");
    if (!(file.frameTime > 0)) r.fail(r.line(), "Frame Time must be more than 0");
    std::size_t frame = 0;
    const std::size_t cols = file.channelCount;
    // Frames are kept as read: a file claiming a billion frames costs what it holds.
    while (static_cast<double>(frame) < claimed) {
        if (!r.next(w))
            r.fail(r.line() - 1, "MOTION ends after " + std::to_string(frame) + " frames; Frames: says " + claimedText);
        if (w.size() != cols)
            r.fail(r.line(), "frame " + std::to_string(frame) + " has " + std::to_string(w.size()) + " numbers; the hierarchy has " + std::to_string(cols) + " channels");
        for (std::string_view v : w) file.frames.push_back(r.number(v, "frame " + std::to_string(frame)));
        ++frame;
    }
    file.frameCount = frame;
    if (cols == 0) file.warnings.push_back(name + ": the hierarchy has no channels: nothing moves");
    if (r.next(w)) file.warnings.push_back(name + ": line " + std::to_string(r.line()) + ": text after the last of the " + std::to_string(frame) + " frames is ignored");
    return file;
}

}  // namespace kinema::detail
