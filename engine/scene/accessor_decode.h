#pragma once
// Internal to scene/: bounds-checked reads of accessors into plain arrays.
// Normalized integers follow the glTF spec's formulas (e.g. max(c / 32767, -1)),
// sparse substitution is applied, a sparse accessor without bufferView starts
// from zeros, and every float is checked finite.
#include <cstdint>
#include <initializer_list>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "scene/import_context.h"

namespace penumbra::scene::detail {

uint32_t component_count(int type);        // SCALAR 1 ... MAT4 16; 0 if unknown
uint32_t component_size(int component_type);  // bytes; 0 if unknown
const char* type_name(int type);

// Returns the accessor, failing at `where` if `index` does not name one.
const tinygltf::Accessor& accessor_at(const ImportContext& ctx, int index, std::string_view where);

// Floats, count * components of them. `where` names the referencing property.
std::vector<float> read_floats(const ImportContext& ctx, int index, std::string_view where);
// Unsigned integers (UNSIGNED_BYTE/SHORT/INT, not normalized).
std::vector<uint32_t> read_uints(const ImportContext& ctx, int index, std::string_view where);

// Fails unless the accessor has `type` and (if `components` non-empty) one of
// those component types.
void expect_accessor(const ImportContext& ctx, int index, std::string_view where, int type,
                     std::initializer_list<int> component_types);

// The checked byte range of a bufferView within its buffer's data.
std::span<const uint8_t> buffer_view_bytes(const ImportContext& ctx, int view, std::string_view where);

}  // namespace penumbra::scene::detail
