#include "io/detail/gltf_checker.h"

#include <cmath>

namespace kinema::gltf::detail {

void Checker::problem(const std::string& where, const std::string& what) { out_.push_back((where.empty() ? "the file" : where) + ": " + what); }

const char* Checker::kindOf(const json& j)
{
    switch (j.type()) {
    case json::value_t::null: return "null";
    case json::value_t::boolean: return "a boolean";
    case json::value_t::string: return "a string";
    case json::value_t::array: return "an array";
    case json::value_t::object: return "an object";
    default: return "a number";
    }
}

std::size_t Checker::count(const std::string& key) const
{
    auto it = root_.find(key);
    return it != root_.end() && it->is_array() ? it->size() : 0;
}

const json* Checker::indexed(const char* list, const json& obj, const char* key) const
{
    if (!obj.is_object() || !obj.contains(key) || !obj[key].is_number_unsigned()) return nullptr;
    const auto it = root_.find(list);
    if (it == root_.end() || !it->is_array()) return nullptr;
    const std::size_t i = obj[key].get<std::size_t>();
    if (i >= it->size() || !(*it)[i].is_object()) return nullptr;
    return &(*it)[i];
}

bool Checker::required(const json& obj, const char* key, const std::string& where)
{
    if (!obj.is_object() || obj.contains(key)) return obj.is_object();
    problem(where, std::string("property '") + key + "' must be defined");
    return false;
}

void Checker::referenceValue(const json& v, const std::string& where, const std::string& target, std::size_t size)
{
    if (!v.is_number_integer() || v.get<long long>() < 0)
        problem(where, std::string("is ") + kindOf(v) + (v.is_number() ? " that is not an index" : "") + ", not an index into " + target);
    else if (static_cast<std::size_t>(v.get<long long>()) >= size)
        problem(where, "refers to " + target + "[" + std::to_string(v.get<long long>()) + "], which does not exist");
}

const json* Checker::array(const json& obj, const char* key, const std::string& where, bool mayBeEmpty)
{
    if (!obj.is_object() || !obj.contains(key)) return nullptr;
    const json& v = obj[key];
    if (!v.is_array()) {
        problem(dot(where, key), std::string("is ") + kindOf(v) + ", not an array");
        return nullptr;
    }
    if (v.empty() && !mayBeEmpty) problem(dot(where, key), "is an empty array");
    return &v;
}

const json* Checker::object(const json& obj, const char* key, const std::string& where)
{
    if (!obj.is_object() || !obj.contains(key)) return nullptr;
    const json& v = obj[key];
    if (!v.is_object()) {
        problem(dot(where, key), std::string("is ") + kindOf(v) + ", not an object");
        return nullptr;
    }
    return &v;
}

void Checker::number(const json& obj, const char* key, const std::string& where, bool positive, bool nonZero)
{
    if (!obj.is_object() || !obj.contains(key)) return;
    const json& v = obj[key];
    if (!v.is_number()) {
        problem(dot(where, key), std::string("is ") + kindOf(v) + ", not a number");
        return;
    }
    const double d = v.get<double>();
    if (!std::isfinite(d) || (positive && d <= 0) || (nonZero && d == 0)) problem(dot(where, key), "value " + v.dump() + " is out of range");
}

void Checker::check(const Collection& collection)
{
    auto it = root_.find(collection.name);
    if (it == root_.end()) return;
    if (!it->is_array()) {
        problem(collection.name, std::string("is ") + kindOf(*it) + ", not an array");
        return;
    }
    if (it->empty()) problem(collection.name, "is an empty array (leave it out instead)");
    for (std::size_t i = 0; i < it->size(); ++i) {
        const json& element = (*it)[i];
        if (!element.is_object())
            problem(at(collection.name, i), std::string("is ") + kindOf(element) + ", not an object");
        else
            check(*collection.schema, element, at(collection.name, i), nullptr, "");
    }
}

void Checker::check(const Schema& schema, const json& obj, const std::string& where, const json* holder, const std::string& holderWhere)
{
    if (!obj.is_object()) return;
    for (const char* key : schema.required) required(obj, key, where);
    for (const Reference& r : schema.references) reference(r, obj, where, holder, holderWhere);
    for (const Child& c : schema.children) {
        if (!c.many) {
            if (const json* child = object(obj, c.key, where)) check(*c.schema, *child, dot(where, c.key), &obj, where);
            continue;
        }
        const json* list = array(obj, c.key, where);
        if (!list) continue;
        for (std::size_t i = 0; i < list->size(); ++i) {
            const std::string w = at(dot(where, c.key), i);
            if (!(*list)[i].is_object())
                problem(w, std::string("is ") + kindOf((*list)[i]) + ", not an object");
            else
                check(*c.schema, (*list)[i], w, &obj, where);
        }
    }
    if (schema.rules) schema.rules(*this, obj, where);
}

void Checker::reference(const Reference& r, const json& obj, const std::string& where, const json* holder, const std::string& holderWhere)
{
    const bool self = r.key[0] == '\0';
    if (!self && !obj.contains(r.key)) return;
    const json& v = self ? obj : obj[r.key];
    const std::string w = self ? where : dot(where, r.key);
    switch (r.form) {
    case Form::Index: referenceValue(v, w, r.target, count(r.target)); break;
    case Form::Indices:
        if (const json* list = array(obj, r.key, where))
            for (std::size_t k = 0; k < list->size(); ++k) referenceValue((*list)[k], at(w, k), r.target, count(r.target));
        break;
    case Form::IndexValues:
        if (!v.is_object()) {
            problem(w, std::string("is ") + kindOf(v) + ", not an object");
            break;
        }
        for (auto a = v.begin(); a != v.end(); ++a) referenceValue(*a, dot(w, a.key()), r.target, count(r.target));
        break;
    case Form::SiblingIndex: {
        // The holder's array, when it is one (an animation's samplers for its channels).
        const json* list = holder && holder->contains(r.target) && (*holder)[r.target].is_array() ? &(*holder)[r.target] : nullptr;
        referenceValue(v, w, dot(holderWhere, r.target), list ? list->size() : 0);
        break;
    }
    }
}

}  // namespace kinema::gltf::detail
