#pragma once
// What gltf_check.cpp's table is made of, and the walk that applies it (not a public API).
// A Schema is one kind of glTF object: the properties it must define, the properties that
// are indices into other collections, the objects it holds, and the value rules a table
// cannot say (gltf_check_rules.cpp).
#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace kinema::gltf::detail {

using nlohmann::json;

class Checker;
// The value rules of one kind of object, given the object (always a JSON object) and its name.
using Rules = void (*)(Checker&, const json& object, const std::string& where);

enum class Form {
    Index,         // obj[key] is an index into the top-level collection `target`
    Indices,       // obj[key] is a non-empty array of such indices
    IndexValues,   // obj[key] is an object whose every value is one (key "": obj itself)
    SiblingIndex,  // obj[key] is an index into the array `target` of the object holding obj
};

struct Reference {
    const char* key;
    const char* target;
    Form form = Form::Index;
};

struct Schema;
struct Child {
    const char* key;
    const Schema* schema;
    bool many = false;  // a non-empty array of such objects; else one object
};

struct Schema {
    std::vector<const char*> required;
    std::vector<Reference> references;
    std::vector<Child> children;
    Rules rules = nullptr;
};

// A top-level array of objects of one schema.
struct Collection {
    const char* name;
    const Schema* schema;
};

class Checker {
public:
    Checker(const json& root, std::vector<std::string>& out, bool glb, bool glbHasBin)
        : root_(root), out_(out), glb_(glb), glbHasBin_(glbHasBin) {}

    const json& root() const { return root_; }
    bool glb() const { return glb_; }
    bool glbHasBin() const { return glbHasBin_; }

    // "<where>: <what>", where "" is "the file".
    void problem(const std::string& where, const std::string& what);
    static std::string at(const std::string& where, std::size_t i) { return where + "[" + std::to_string(i) + "]"; }
    static std::string dot(const std::string& where, const std::string& key) { return where.empty() ? key : where + "." + key; }
    static const char* kindOf(const json& j);

    // The size of top-level array `key` (0 when absent or not an array).
    std::size_t count(const std::string& key) const;
    // root[list][obj[key]] when obj[key] is a valid index and that element is an object.
    const json* indexed(const char* list, const json& obj, const char* key) const;

    // Each reports what is wrong under `where` and returns false / nullptr when it cannot go on.
    bool required(const json& obj, const char* key, const std::string& where);
    void referenceValue(const json& v, const std::string& where, const std::string& target, std::size_t size);
    const json* array(const json& obj, const char* key, const std::string& where, bool mayBeEmpty = false);
    const json* object(const json& obj, const char* key, const std::string& where);
    void number(const json& obj, const char* key, const std::string& where, bool positive, bool nonZero = false);

    // A top-level collection: an array, not empty, of objects, each checked against `schema`.
    void check(const Collection& collection);
    // `obj` (named `where`) against `schema`; `holder` is the object whose array holds it.
    void check(const Schema& schema, const json& obj, const std::string& where, const json* holder, const std::string& holderWhere);

private:
    void reference(const Reference& r, const json& obj, const std::string& where, const json* holder, const std::string& holderWhere);

    const json& root_;
    std::vector<std::string>& out_;
    bool glb_, glbHasBin_;
};

}  // namespace kinema::gltf::detail
