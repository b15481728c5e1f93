#pragma once
// The glTF 2.0 JSON schema's type, range, length, reference and list rules
// for every field the importer reads (json_schema.cpp holds the table).
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json_fwd.hpp>

namespace penumbra::scene::detail {

// Throws ImportFailure naming the first field that breaks an error rule;
// a value outside its field's list of allowed values adds a warning.
void check_json_schema(std::string_view file, const nlohmann::json& root, std::vector<std::string>& warnings);

}  // namespace penumbra::scene::detail
