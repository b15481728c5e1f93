// Accessor and bufferView validation and decoding. Every bound is computed in
// 64 bits with overflow checks, so no count or offset from the file can make
// a read leave its bufferView, or a bufferView leave its buffer.
#include "scene/accessor_decode.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "scene/import_passes.h"

namespace penumbra::scene::detail {
namespace {

std::string accessor_name(int index) { return "accessors[" + std::to_string(index) + "]"; }

bool add_overflows(uint64_t a, uint64_t b, uint64_t* out) { return __builtin_add_overflow(a, b, out); }
bool mul_overflows(uint64_t a, uint64_t b, uint64_t* out) { return __builtin_mul_overflow(a, b, out); }

// Rows of a matrix type, 0 for vectors.
uint32_t matrix_rows(int type) {
  switch (type) {
    case TINYGLTF_TYPE_MAT2: return 2;
    case TINYGLTF_TYPE_MAT3: return 3;
    case TINYGLTF_TYPE_MAT4: return 4;
    default: return 0;
  }
}

// Byte offset of component c inside an element: matrix columns of 1- and
// 2-byte components start on 4-byte boundaries (glTF 2.0, 3.6.2.4).
uint64_t component_offset(int type, uint32_t csize, uint32_t c) {
  const uint32_t rows = matrix_rows(type);
  if (rows == 0 || csize == 4) return uint64_t{c} * csize;
  const uint64_t column_stride = (rows * csize + 3u) / 4u * 4u;
  return (c / rows) * column_stride + (c % rows) * csize;
}

uint64_t element_size(int type, uint32_t csize) {
  const uint32_t comps = component_count(type);
  return component_offset(type, csize, comps - 1) + csize;
}

double read_component(const uint8_t* p, int component_type) {
  switch (component_type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE: { int8_t v; std::memcpy(&v, p, 1); return v; }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return *p;
    case TINYGLTF_COMPONENT_TYPE_SHORT: { int16_t v; std::memcpy(&v, p, 2); return v; }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: { uint16_t v; std::memcpy(&v, p, 2); return v; }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: { uint32_t v; std::memcpy(&v, p, 4); return v; }
    case TINYGLTF_COMPONENT_TYPE_FLOAT: { float v; std::memcpy(&v, p, 4); return v; }
    default: return 0.0;
  }
}

// glTF 2.0, 3.11 "Animations" / KHR_mesh_quantization's normalization formulas.
float normalize(double c, int component_type) {
  switch (component_type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE: return std::max(static_cast<float>(c) / 127.0f, -1.0f);
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return static_cast<float>(c) / 255.0f;
    case TINYGLTF_COMPONENT_TYPE_SHORT: return std::max(static_cast<float>(c) / 32767.0f, -1.0f);
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return static_cast<float>(c) / 65535.0f;
    default: return static_cast<float>(c);
  }
}

bool is_unsigned_int(int ct) {
  return ct == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE || ct == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT ||
         ct == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
}

// Fails unless [offset, offset + stride * (count - 1) + element) lies in a view of `length` bytes.
void check_range(const ImportContext& ctx, const std::string& where, uint64_t offset, uint64_t stride, uint64_t count,
                 uint64_t element, uint64_t length, int view) {
  uint64_t span = 0, end = 0;
  if (count == 0 || mul_overflows(stride, count - 1, &span) || add_overflows(span, element, &span) ||
      add_overflows(offset, span, &end) || end > length)
    ctx.fail(where, "runs past bufferView " + std::to_string(view) + " (" + std::to_string(length) + " bytes)");
}

// visit(k, raw) for each component k (element * components + component) the
// accessor's bufferView stores, before any sparse substitution.
template <class Visit>
void visit_stored(const ImportContext& ctx, int index, Visit visit) {
  const tinygltf::Accessor& a = ctx.model.accessors[size_t(index)];
  const uint32_t comps = component_count(a.type), csize = component_size(a.componentType);
  const uint64_t elem = element_size(a.type, csize);
  const auto bytes = buffer_view_bytes(ctx, a.bufferView, accessor_name(index));
  const uint64_t stride = ctx.model.bufferViews[size_t(a.bufferView)].byteStride ? ctx.model.bufferViews[size_t(a.bufferView)].byteStride : elem;
  for (size_t i = 0; i < a.count; ++i)
    for (uint32_t c = 0; c < comps; ++c)
      visit(i * comps + c, read_component(bytes.data() + a.byteOffset + i * stride + component_offset(a.type, csize, c), a.componentType));
}

template <class T, class Convert>
std::vector<T> gather(const ImportContext& ctx, int index, Convert convert) {
  const tinygltf::Accessor& a = ctx.model.accessors[size_t(index)];
  const uint32_t comps = component_count(a.type), csize = component_size(a.componentType);
  std::vector<T> out(a.count * comps, T{});  // a sparse accessor without bufferView starts from zeros
  const uint64_t elem = element_size(a.type, csize);
  if (a.bufferView >= 0) visit_stored(ctx, index, [&](size_t k, double raw) { out[k] = convert(raw); });
  if (a.sparse.isSparse) {
    const auto idx = buffer_view_bytes(ctx, a.sparse.indices.bufferView, accessor_name(index) + ".sparse.indices");
    const auto val = buffer_view_bytes(ctx, a.sparse.values.bufferView, accessor_name(index) + ".sparse.values");
    const uint32_t isize = component_size(a.sparse.indices.componentType);
    for (size_t s = 0; s < size_t(a.sparse.count); ++s) {
      const auto target = static_cast<size_t>(read_component(idx.data() + size_t(a.sparse.indices.byteOffset) + s * isize, a.sparse.indices.componentType));
      for (uint32_t c = 0; c < comps; ++c)
        out[target * comps + c] = convert(read_component(val.data() + size_t(a.sparse.values.byteOffset) + s * elem + component_offset(a.type, csize, c), a.componentType));
    }
  }
  return out;
}

// min and max, where given, are exactly the per-component extremes of the
// stored values (glTF 2.0, 5.1.7; the validator's ACCESSOR_MIN/MAX_MISMATCH,
// errors), compared at the component's own precision: a float's bound as a float.
void check_bounds(const ImportContext& ctx, int index, const tinygltf::Accessor& a) {
  const std::string where = accessor_name(index);
  const uint32_t comps = component_count(a.type);
  for (const auto* bound : {&a.minValues, &a.maxValues})
    if (!bound->empty() && bound->size() != comps)
      ctx.fail(where + (bound == &a.minValues ? ".min" : ".max"),
               "has " + std::to_string(bound->size()) + " numbers for a " + type_name(a.type) + " accessor");
  // Without a bufferView the values are zeros, which the validator does not hold the bounds to.
  if ((a.minValues.empty() && a.maxValues.empty()) || a.bufferView < 0) return;
  const bool is_float = a.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT;
  const auto precise = [&](double v) { return is_float ? double(static_cast<float>(v)) : v; };
  std::vector<double> lo(comps, INFINITY), hi(comps, -INFINITY);
  bool finite = true;
  const auto extend = [&](size_t k, double v) {
    finite = finite && std::isfinite(v);
    lo[k % comps] = std::min(lo[k % comps], v);
    hi[k % comps] = std::max(hi[k % comps], v);
  };
  // Streamed from the buffer (a large POSITION would take as many doubles
  // again); a sparse accessor's substitutions need its values gathered.
  if (a.sparse.isSparse) {
    const std::vector<double> values = gather<double>(ctx, index, [](double raw) { return raw; });
    for (size_t k = 0; k < values.size(); ++k) extend(k, values[k]);
  } else {
    visit_stored(ctx, index, extend);
  }
  if (!finite) return;  // read_floats names the element
  for (uint32_t c = 0; c < comps; ++c) {
    const std::string at = "[" + std::to_string(c) + "]";
    if (!a.minValues.empty() && precise(a.minValues[c]) != lo[c])
      ctx.fail(where + ".min" + at, std::to_string(a.minValues[c]) + " is not the least value, " + std::to_string(lo[c]));
    if (!a.maxValues.empty() && precise(a.maxValues[c]) != hi[c])
      ctx.fail(where + ".max" + at, std::to_string(a.maxValues[c]) + " is not the greatest value, " + std::to_string(hi[c]));
  }
}

void validate_sparse(const ImportContext& ctx, int index, const tinygltf::Accessor& a, uint64_t elem) {
  const std::string where = accessor_name(index) + ".sparse";
  if (a.sparse.count < 1 || uint64_t(a.sparse.count) > a.count)
    ctx.fail(where + ".count", std::to_string(a.sparse.count) + " is outside 1.." + std::to_string(a.count));
  const int iv = a.sparse.indices.bufferView, vv = a.sparse.values.bufferView;
  if (iv < 0 || size_t(iv) >= ctx.model.bufferViews.size()) ctx.fail(where + ".indices.bufferView", "bufferView " + std::to_string(iv) + " does not exist");
  if (vv < 0 || size_t(vv) >= ctx.model.bufferViews.size()) ctx.fail(where + ".values.bufferView", "bufferView " + std::to_string(vv) + " does not exist");
  if (!is_unsigned_int(a.sparse.indices.componentType)) ctx.fail(where + ".indices.componentType", "must be an unsigned integer type");
  if (a.sparse.indices.byteOffset < 0 || a.sparse.values.byteOffset < 0) ctx.fail(where, "negative byteOffset");
  const uint32_t isize = component_size(a.sparse.indices.componentType);
  if (a.sparse.indices.byteOffset % int(isize) != 0) ctx.fail(where + ".indices.byteOffset", "not aligned to its component size");
  const auto& ivw = ctx.model.bufferViews[size_t(iv)];
  const auto& vvw = ctx.model.bufferViews[size_t(vv)];
  check_range(ctx, where + ".indices", uint64_t(a.sparse.indices.byteOffset), isize, uint64_t(a.sparse.count), isize, ivw.byteLength, iv);
  check_range(ctx, where + ".values", uint64_t(a.sparse.values.byteOffset), elem, uint64_t(a.sparse.count), elem, vvw.byteLength, vv);
  // Indices strictly increasing and inside the accessor (checked here so gather() can trust them).
  const auto idx = buffer_view_bytes(ctx, iv, where + ".indices");
  double previous = -1.0;
  for (size_t s = 0; s < size_t(a.sparse.count); ++s) {
    const double v = read_component(idx.data() + size_t(a.sparse.indices.byteOffset) + s * isize, a.sparse.indices.componentType);
    if (v <= previous || v >= double(a.count))
      ctx.fail(where + ".indices", "index " + std::to_string(uint64_t(v)) + " at " + std::to_string(s) + " is not increasing or >= count " + std::to_string(a.count));
    previous = v;
  }
}

}  // namespace

uint32_t component_count(int type) {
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

uint32_t component_size(int component_type) {
  switch (component_type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return 1;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return 2;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
    case TINYGLTF_COMPONENT_TYPE_FLOAT: return 4;
    default: return 0;
  }
}

const char* type_name(int type) {
  switch (type) {
    case TINYGLTF_TYPE_SCALAR: return "SCALAR";
    case TINYGLTF_TYPE_VEC2: return "VEC2";
    case TINYGLTF_TYPE_VEC3: return "VEC3";
    case TINYGLTF_TYPE_VEC4: return "VEC4";
    case TINYGLTF_TYPE_MAT2: return "MAT2";
    case TINYGLTF_TYPE_MAT3: return "MAT3";
    case TINYGLTF_TYPE_MAT4: return "MAT4";
    default: return "unknown type";
  }
}

void validate_buffers_and_views(const ImportContext& ctx) {
  const auto& m = ctx.model;
  for (size_t b = 0; b < m.buffers.size(); ++b) {
    const uint64_t declared = b < ctx.facts.buffer_byte_lengths.size() ? ctx.facts.buffer_byte_lengths[b] : m.buffers[b].data.size();
    if (m.buffers[b].data.size() < declared)
      ctx.fail("buffers[" + std::to_string(b) + "].byteLength",
               std::to_string(declared) + " is more than the " + std::to_string(m.buffers[b].data.size()) + " bytes of data");
  }
  for (size_t v = 0; v < m.bufferViews.size(); ++v) {
    const auto& view = m.bufferViews[v];
    const std::string where = "bufferViews[" + std::to_string(v) + "]";
    if (view.buffer < 0 || size_t(view.buffer) >= m.buffers.size()) ctx.fail(where + ".buffer", "buffer " + std::to_string(view.buffer) + " does not exist");
    if (view.byteLength < 1) ctx.fail(where + ".byteLength", "must be at least 1");
    const uint64_t size = size_t(view.buffer) < ctx.facts.buffer_byte_lengths.size() ? ctx.facts.buffer_byte_lengths[size_t(view.buffer)] : m.buffers[size_t(view.buffer)].data.size();
    uint64_t end = 0;
    if (add_overflows(view.byteOffset, view.byteLength, &end) || end > size)
      ctx.fail(where, "runs past buffer " + std::to_string(view.buffer) + " (" + std::to_string(size) + " bytes)");
    if (view.byteStride != 0 && (view.byteStride < 4 || view.byteStride > 252 || view.byteStride % 4 != 0))
      ctx.fail(where + ".byteStride", std::to_string(view.byteStride) + " is not a multiple of 4 in 4..252");
    if (view.byteStride > view.byteLength)
      ctx.fail(where + ".byteStride", std::to_string(view.byteStride) + " is more than the view's byteLength " + std::to_string(view.byteLength));
  }
}

void validate_all_accessors(const ImportContext& ctx) {
  for (size_t i = 0; i < ctx.model.accessors.size(); ++i) {
    const auto& a = ctx.model.accessors[i];
    const int index = int(i);
    const std::string where = accessor_name(index);
    const uint32_t csize = component_size(a.componentType), comps = component_count(a.type);
    if (csize == 0) ctx.fail(where + ".componentType", std::to_string(a.componentType) + " is not a glTF component type");
    if (comps == 0) ctx.fail(where + ".type", "is not a glTF accessor type");
    if (a.count < 1) ctx.fail(where + ".count", "must be at least 1");
    if (a.count > ctx.options.max_accessor_count) ctx.fail(where + ".count", "over the cap");
    if (a.normalized && (a.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT || a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT))
      ctx.fail(where + ".normalized", "only byte and short components can be normalized");
    const uint64_t elem = element_size(a.type, csize);
    if (a.bufferView >= 0) {
      if (size_t(a.bufferView) >= ctx.model.bufferViews.size()) ctx.fail(where + ".bufferView", "bufferView " + std::to_string(a.bufferView) + " does not exist");
      const auto& view = ctx.model.bufferViews[size_t(a.bufferView)];
      if (view.byteStride != 0 && view.byteStride < elem)
        ctx.fail(where, "bufferView " + std::to_string(a.bufferView) + " byteStride " + std::to_string(view.byteStride) + " is smaller than the element size " + std::to_string(elem));
      if (a.byteOffset % csize != 0 || (view.byteOffset + a.byteOffset) % csize != 0)
        ctx.fail(where + ".byteOffset", "offset " + std::to_string(view.byteOffset + a.byteOffset) + " is not a multiple of the component size " + std::to_string(csize));
      if (view.byteStride % csize != 0) ctx.fail(where, "byteStride is not a multiple of the component size");
      check_range(ctx, where, a.byteOffset, view.byteStride ? view.byteStride : elem, a.count, elem, view.byteLength, a.bufferView);
    } else if (a.bufferView != -1) {
      ctx.fail(where + ".bufferView", "bufferView " + std::to_string(a.bufferView) + " does not exist");
    }
    if (a.sparse.isSparse) validate_sparse(ctx, index, a, elem);
    check_bounds(ctx, index, a);
  }
}

std::span<const uint8_t> buffer_view_bytes(const ImportContext& ctx, int view, std::string_view where) {
  if (view < 0 || size_t(view) >= ctx.model.bufferViews.size()) ctx.fail(where, "bufferView " + std::to_string(view) + " does not exist");
  const auto& v = ctx.model.bufferViews[size_t(view)];
  const auto& data = ctx.model.buffers[size_t(v.buffer)].data;  // ranges checked in validate_buffers_and_views
  return std::span<const uint8_t>(data.data() + v.byteOffset, v.byteLength);
}

const tinygltf::Accessor& accessor_at(const ImportContext& ctx, int index, std::string_view where) {
  if (index < 0 || size_t(index) >= ctx.model.accessors.size()) ctx.fail(where, "accessor " + std::to_string(index) + " does not exist");
  return ctx.model.accessors[size_t(index)];
}

void expect_accessor(const ImportContext& ctx, int index, std::string_view where, int type, std::initializer_list<int> component_types) {
  const auto& a = accessor_at(ctx, index, where);
  if (a.type != type) ctx.fail(where, "accessor " + std::to_string(index) + " is " + type_name(a.type) + ", expected " + type_name(type));
  if (component_types.size() && std::find(component_types.begin(), component_types.end(), a.componentType) == component_types.end())
    ctx.fail(where, "accessor " + std::to_string(index) + " has component type " + std::to_string(a.componentType) + ", not allowed here");
}

std::vector<float> read_floats(const ImportContext& ctx, int index, std::string_view where) {
  const auto& a = accessor_at(ctx, index, where);
  const bool norm = a.normalized;
  const int ct = a.componentType;
  std::vector<float> out = gather<float>(ctx, index, [&](double raw) { return norm ? normalize(raw, ct) : static_cast<float>(raw); });
  const uint32_t comps = component_count(a.type);
  for (size_t i = 0; i < out.size(); ++i)
    if (!std::isfinite(out[i]))
      ctx.fail(where, "accessor " + std::to_string(index) + " element " + std::to_string(i / comps) + " is not finite");
  return out;
}

std::vector<uint32_t> read_uints(const ImportContext& ctx, int index, std::string_view where) {
  const auto& a = accessor_at(ctx, index, where);
  if (!is_unsigned_int(a.componentType) || a.normalized)
    ctx.fail(where, "accessor " + std::to_string(index) + " must hold unsigned integers");
  return gather<uint32_t>(ctx, index, [](double raw) { return static_cast<uint32_t>(raw); });
}

}  // namespace penumbra::scene::detail
