// URI checks. A relative URI must stay inside the asset's folder once
// percent-decoded; malformed escapes are rejected rather than guessed at
// (tinygltf 2.7's decoder turned "%!Q..." into the folder itself, issue 416).
#include <cctype>

#include "scene/import_passes.h"

namespace penumbra::scene::detail {
namespace {

int hex_value(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

bool has_scheme(std::string_view uri) {
  // RFC 3986: scheme = ALPHA *( ALPHA / DIGIT / "+" / "-" / "." ) ":"
  const size_t colon = uri.find(':');
  if (colon == std::string_view::npos) return false;
  const size_t slash = uri.find('/');
  return slash == std::string_view::npos || colon < slash;  // a ':' before any '/' is a scheme (or an empty one)
}

}  // namespace

std::string check_relative_uri(std::string_view uri, std::string* decoded) {
  if (uri.empty()) return "empty URI";
  if (has_scheme(uri)) return "URI '" + std::string(uri) + "' has a scheme; only relative paths are allowed";
  if (uri.front() == '/' || uri.front() == '\\') return "URI '" + std::string(uri) + "' is absolute";
  std::string out;
  for (size_t i = 0; i < uri.size(); ++i) {
    char c = uri[i];
    if (c == '%') {
      const int hi = i + 2 < uri.size() ? hex_value(uri[i + 1]) : -1;
      const int lo = i + 2 < uri.size() ? hex_value(uri[i + 2]) : -1;
      if (hi < 0 || lo < 0) return "URI '" + std::string(uri) + "' has a malformed percent escape";
      c = static_cast<char>(hi * 16 + lo);
      i += 2;
    }
    if (c == '\0' || c == '\\') return "URI '" + std::string(uri) + "' decodes to a NUL or backslash";
    if (c == '?' || c == '#') break;  // query/fragment are not part of the path
    out.push_back(c);
  }
  if (out.empty() || out.front() == '/') return "URI '" + std::string(uri) + "' is absolute or empty after decoding";
  // Every segment: no "..", no empty name at the end.
  size_t start = 0;
  while (start <= out.size()) {
    size_t end = out.find('/', start);
    if (end == std::string::npos) end = out.size();
    const std::string_view segment(out.data() + start, end - start);
    if (segment == "..") return "URI '" + std::string(uri) + "' leaves the asset's folder";
    if (segment.empty() && end == out.size()) return "URI '" + std::string(uri) + "' names a folder";
    start = end + 1;
  }
  if (decoded) *decoded = out;
  return {};
}

std::string check_data_uri(std::string_view uri, uint64_t* decoded_bytes) {
  // data:[<mediatype>][;base64],<data> with only base64 payloads accepted,
  // because binary glTF payloads are never percent-encoded text in practice.
  const std::string shown = std::string(uri.substr(0, 48)) + (uri.size() > 48 ? "..." : "");
  const size_t comma = uri.find(',');
  if (comma == std::string_view::npos) return "data URI '" + shown + "' has no ','";
  const std::string_view header = uri.substr(5, comma - 5);
  constexpr std::string_view kBase64 = ";base64";
  if (header.size() < kBase64.size() || header.substr(header.size() - kBase64.size()) != kBase64)
    return "data URI '" + shown + "' is not base64";
  const std::string_view mime = header.substr(0, header.size() - kBase64.size());
  if (mime.find(';') != std::string_view::npos || mime.find(',') != std::string_view::npos)
    return "data URI '" + shown + "' has a malformed media type";
  const std::string_view payload = uri.substr(comma + 1);
  if (payload.size() % 4 != 0) return "data URI '" + shown + "' has a base64 length not a multiple of 4";
  size_t padding = 0;
  for (size_t i = 0; i < payload.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(payload[i]);
    if (c == '=') {
      if (i + 2 < payload.size()) return "data URI '" + shown + "' has '=' inside its base64";
      ++padding;
    } else if (!(std::isalnum(c) || c == '+' || c == '/') || padding > 0) {
      return "data URI '" + shown + "' has an invalid base64 character";
    }
  }
  *decoded_bytes = payload.size() / 4 * 3 - padding;
  return {};
}

}  // namespace penumbra::scene::detail
