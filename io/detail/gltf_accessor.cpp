#include "io/detail/gltf_accessor.h"

#include <tiny_gltf.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>

namespace kinema::gltf {

std::size_t componentBytes(int componentType)
{
    switch (componentType) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return 1;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return 2;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
    case TINYGLTF_COMPONENT_TYPE_FLOAT: return 4;
    default: return 0;  // INT (5124) and anything else are not glTF 2.0 accessor types
    }
}

namespace {

template <class T>
T load(const unsigned char* p)
{
    T v;
    std::memcpy(&v, p, sizeof v);
    return v;
}

}  // namespace

double decodeComponent(const unsigned char* p, int componentType, bool normalized)
{
    // three.js: getNormalizedComponentScale, then stored in a Float32Array.
    auto scaled = [&](double raw, double scale) {
        return normalized ? static_cast<double>(static_cast<float>(raw * scale)) : raw;
    };
    switch (componentType) {
    case TINYGLTF_COMPONENT_TYPE_BYTE: return scaled(load<std::int8_t>(p), 1.0 / 127);
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return scaled(load<std::uint8_t>(p), 1.0 / 255);
    case TINYGLTF_COMPONENT_TYPE_SHORT: return scaled(load<std::int16_t>(p), 1.0 / 32767);
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return scaled(load<std::uint16_t>(p), 1.0 / 65535);
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: return load<std::uint32_t>(p);
    case TINYGLTF_COMPONENT_TYPE_FLOAT: return load<float>(p);
    default: return 0;
    }
}

namespace {

// The bytes [offset, offset + length) of buffer view `view`, checked against its buffer.
struct Span {
    const unsigned char* data = nullptr;
    std::size_t size = 0;
};

Span viewSpan(const tinygltf::Model& model, const std::vector<BufferBytes>& buffers, int view, const std::string& who)
{
    if (view < 0 || static_cast<std::size_t>(view) >= model.bufferViews.size())
        throw AccessorError(who + ": bufferView " + std::to_string(view) + " does not exist");
    const tinygltf::BufferView& bv = model.bufferViews[static_cast<std::size_t>(view)];
    const std::string bw = who + ": bufferView " + std::to_string(view);
    if (bv.buffer < 0 || static_cast<std::size_t>(bv.buffer) >= buffers.size())
        throw AccessorError(bw + ": buffer " + std::to_string(bv.buffer) + " does not exist");
    const BufferBytes& data = buffers[static_cast<std::size_t>(bv.buffer)];
    if (bv.byteOffset > data.size || bv.byteLength > data.size - bv.byteOffset)
        throw AccessorError(bw + ": bytes " + std::to_string(bv.byteOffset) + " to " +
                            std::to_string(static_cast<std::uint64_t>(bv.byteOffset) + bv.byteLength) + " lie outside buffer " +
                            std::to_string(bv.buffer) + " (" + std::to_string(data.size) + " bytes)");
    return {data.data + bv.byteOffset, bv.byteLength};
}

// The first element of `count` (of `components` float32 each, `stride` bytes apart) that
// holds an infinity or a NaN (exponent bits all set), or `count` if none does. Elements
// are checked a block at a time with no early exit, so the compiler can vectorise the
// common case, a block with none.
std::size_t firstNonFinite(const unsigned char* bytes, std::size_t count, std::size_t stride, std::size_t components)
{
    constexpr std::uint32_t kExponent = 0x7f800000u;
    auto bad = [&](std::size_t e, std::size_t c) {
        std::uint32_t bits;
        std::memcpy(&bits, bytes + e * stride + c * 4, sizeof bits);
        return (bits & kExponent) == kExponent;
    };
    constexpr std::size_t kBlock = 1024;
    for (std::size_t begin = 0; begin < count; begin += kBlock) {
        const std::size_t end = std::min(count, begin + kBlock);
        bool any = false;
        if (stride == components * 4) {  // tightly packed: one run of floats
            const unsigned char* run = bytes + begin * stride;
            const std::size_t n = (end - begin) * components;
            std::uint32_t found = 0;
            for (std::size_t i = 0; i < n; ++i) {
                std::uint32_t bits;
                std::memcpy(&bits, run + i * 4, sizeof bits);
                found |= static_cast<std::uint32_t>((bits & kExponent) == kExponent);
            }
            any = found != 0;
        } else {
            for (std::size_t e = begin; e < end && !any; ++e)
                for (std::size_t c = 0; c < components; ++c) any = any || bad(e, c);
        }
        if (!any) continue;
        for (std::size_t e = begin; e < end; ++e)
            for (std::size_t c = 0; c < components; ++c)
                if (bad(e, c)) return e;
    }
    return count;
}

}  // namespace

int componentCount(int type)
{
    switch (type) {
    case TINYGLTF_TYPE_SCALAR: return 1;
    case TINYGLTF_TYPE_VEC2: return 2;
    case TINYGLTF_TYPE_VEC3: return 3;
    case TINYGLTF_TYPE_VEC4: return 4;
    case TINYGLTF_TYPE_MAT2: return 4;
    case TINYGLTF_TYPE_MAT3: return 9;
    case TINYGLTF_TYPE_MAT4: return 16;
    default: return 0;
    }
}

const char* typeName(int type)
{
    switch (type) {
    case TINYGLTF_TYPE_SCALAR: return "SCALAR";
    case TINYGLTF_TYPE_VEC2: return "VEC2";
    case TINYGLTF_TYPE_VEC3: return "VEC3";
    case TINYGLTF_TYPE_VEC4: return "VEC4";
    case TINYGLTF_TYPE_MAT2: return "MAT2";
    case TINYGLTF_TYPE_MAT3: return "MAT3";
    case TINYGLTF_TYPE_MAT4: return "MAT4";
    default: return "an unknown type";
    }
}

const char* componentTypeName(int componentType)
{
    switch (componentType) {
    case TINYGLTF_COMPONENT_TYPE_BYTE: return "BYTE";
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return "UNSIGNED_BYTE";
    case TINYGLTF_COMPONENT_TYPE_SHORT: return "SHORT";
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return "UNSIGNED_SHORT";
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: return "UNSIGNED_INT";
    case TINYGLTF_COMPONENT_TYPE_FLOAT: return "FLOAT";
    default: return "an unknown component type";
    }
}

std::vector<BufferBytes> bufferBytes(const tinygltf::Model& model)
{
    std::vector<BufferBytes> out;
    out.reserve(model.buffers.size());
    for (const auto& buffer : model.buffers) out.push_back({buffer.data.data(), buffer.data.size()});
    return out;
}

AccessorView viewAccessor(const tinygltf::Model& model, const std::vector<BufferBytes>& buffers, int index, std::size_t maxUnbackedElements)
{
    const std::string who = "accessor " + std::to_string(index);
    if (index < 0 || static_cast<std::size_t>(index) >= model.accessors.size())
        throw AccessorError(who + ": does not exist (the file has " + std::to_string(model.accessors.size()) + ")");
    const tinygltf::Accessor& a = model.accessors[static_cast<std::size_t>(index)];
    AccessorView out;
    out.components = componentCount(a.type);
    out.componentType = a.componentType;
    out.normalized = a.normalized;
    const std::size_t csize = componentBytes(a.componentType);
    if (out.components == 0) throw AccessorError(who + ": type is not a glTF accessor type");
    if (csize == 0) throw AccessorError(who + ": componentType " + std::to_string(a.componentType) + " is not a glTF accessor component type");
    if (a.normalized && (a.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT || a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT))
        throw AccessorError(who + ": normalized is only allowed for byte and short components");
    if (a.count == 0) throw AccessorError(who + ": count is 0");
    // Keeps every size below computable without overflow.
    constexpr std::size_t kMaxElements = std::size_t(1) << 31;
    if (a.count > kMaxElements) throw AccessorError(who + ": count " + std::to_string(a.count) + " is too large");
    out.count = a.count;
    const std::size_t elementSize = csize * static_cast<std::size_t>(out.components);

    // What the count claims is checked against the bytes that hold it before anything is
    // allocated: a count of 750 million over a 96-byte view is refused at once.
    Span span;
    std::size_t stride = elementSize;
    if (a.bufferView >= 0) {
        span = viewSpan(model, buffers, a.bufferView, who);
        const tinygltf::BufferView& bv = model.bufferViews[static_cast<std::size_t>(a.bufferView)];
        stride = bv.byteStride == 0 ? elementSize : bv.byteStride;
        if (stride < elementSize)
            throw AccessorError(who + ": byteStride " + std::to_string(stride) + " of bufferView " + std::to_string(a.bufferView) +
                                " is smaller than one element (" + std::to_string(elementSize) + " bytes)");
        const std::uint64_t end = static_cast<std::uint64_t>(a.byteOffset) + static_cast<std::uint64_t>(stride) * (out.count - 1) + elementSize;
        if (a.byteOffset > span.size || end > span.size)
            throw AccessorError(who + ": " + std::to_string(out.count) + " elements from byte " + std::to_string(a.byteOffset) +
                                " need " + std::to_string(end) + " bytes; bufferView " + std::to_string(a.bufferView) +
                                " has " + std::to_string(span.size));
    } else if (out.count > maxUnbackedElements) {
        throw AccessorError(who + ": count " + std::to_string(out.count) + " with no bufferView (zeros" +
                            (a.sparse.isSparse ? std::string(", sparse") : std::string()) + ") is more than the " +
                            std::to_string(maxUnbackedElements) + " elements Kinema reads without data behind them");
    }
    if (a.bufferView >= 0 && !a.sparse.isSparse) {  // in place
        out.bytes = span.data + a.byteOffset;
        out.stride = stride;
        if (a.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT) {
            const std::size_t element = firstNonFinite(out.bytes, out.count, stride, static_cast<std::size_t>(out.components));
            if (element < out.count) throw AccessorError(who + ": element " + std::to_string(element) + " is not a finite number");
        }
        return out;  // decoded integers are always finite
    }
    out.values.assign(out.count * static_cast<std::size_t>(out.components), 0.0);
    if (a.bufferView >= 0) {
        for (std::size_t e = 0; e < out.count; ++e) {
            const unsigned char* p = span.data + a.byteOffset + e * stride;
            for (int c = 0; c < out.components; ++c)
                out.values[e * static_cast<std::size_t>(out.components) + static_cast<std::size_t>(c)] =
                    decodeComponent(p + static_cast<std::size_t>(c) * csize, a.componentType, a.normalized);
        }
    }

    if (a.sparse.isSparse) {
        const std::string sw = who + ": sparse";
        if (a.sparse.count <= 0 || static_cast<std::size_t>(a.sparse.count) > out.count)
            throw AccessorError(sw + ": count " + std::to_string(a.sparse.count) + " is not between 1 and the accessor's count " +
                                std::to_string(out.count));
        const std::size_t n = static_cast<std::size_t>(a.sparse.count);
        const int itype = a.sparse.indices.componentType;
        const std::size_t isize = componentBytes(itype);
        if (itype != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE && itype != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
            itype != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
            throw AccessorError(sw + ".indices: componentType must be UNSIGNED_BYTE, UNSIGNED_SHORT or UNSIGNED_INT");
        const Span is = viewSpan(model, buffers, a.sparse.indices.bufferView, sw + ".indices");
        const Span vs = viewSpan(model, buffers, a.sparse.values.bufferView, sw + ".values");
        if (a.sparse.indices.byteOffset < 0 || static_cast<std::uint64_t>(a.sparse.indices.byteOffset) + n * isize > is.size)
            throw AccessorError(sw + ".indices: " + std::to_string(n) + " indices do not fit in bufferView " +
                                std::to_string(a.sparse.indices.bufferView));
        if (a.sparse.values.byteOffset < 0 || static_cast<std::uint64_t>(a.sparse.values.byteOffset) + n * elementSize > vs.size)
            throw AccessorError(sw + ".values: " + std::to_string(n) + " values do not fit in bufferView " +
                                std::to_string(a.sparse.values.bufferView));
        std::uint64_t previous = 0;
        for (std::size_t i = 0; i < n; ++i) {
            const std::uint64_t at = static_cast<std::uint64_t>(
                decodeComponent(is.data + static_cast<std::size_t>(a.sparse.indices.byteOffset) + i * isize, itype, false));
            if (at >= out.count)
                throw AccessorError(sw + ".indices: index " + std::to_string(at) + " at " + std::to_string(i) +
                                    " is not below the accessor's count " + std::to_string(out.count));
            if (i > 0 && at <= previous)
                throw AccessorError(sw + ".indices: not increasing at " + std::to_string(i));
            previous = at;
            const unsigned char* p = vs.data + static_cast<std::size_t>(a.sparse.values.byteOffset) + i * elementSize;
            for (int c = 0; c < out.components; ++c)
                out.values[static_cast<std::size_t>(at) * static_cast<std::size_t>(out.components) + static_cast<std::size_t>(c)] =
                    decodeComponent(p + static_cast<std::size_t>(c) * csize, a.componentType, a.normalized);
        }
    }

    for (std::size_t i = 0; i < out.values.size(); ++i)
        if (!std::isfinite(out.values[i]))
            throw AccessorError(who + ": element " + std::to_string(i / static_cast<std::size_t>(out.components)) +
                                " is not a finite number");
    return out;
}

}  // namespace kinema::gltf
