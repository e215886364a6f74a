// OFF reader (Geomview Object File Format): header, counts, vertex lines, polygon face lines.
#include <vector>

#include "ricciquad/io/format_readers.h"
#include "ricciquad/io/text_scanner.h"
#include "ricciquad/io/vertex_buffer.h"

namespace rq {

namespace {

/// Header keywords whose vertex lines start with x y z (extra normal/color/texture values follow).
bool is_3d_off_keyword(std::string_view keyword) {
  for (std::string_view prefix : {"ST", ""})
    for (std::string_view color : {"C", ""})
      for (std::string_view normal : {"N", ""})
        if (keyword == std::string(prefix) + std::string(color) + std::string(normal) + "OFF") return true;
  return false;
}

/// Next line holding a token, with its scanner positioned before that token; false at the end.
bool next_content_line(LineScanner& lines, TokenScanner& tokens) {
  std::string_view line, token;
  while (lines.next(line)) {
    TokenScanner probe(line);
    if (probe.next(token)) {
      tokens = TokenScanner(line);
      return true;
    }
  }
  return false;
}

/// A non-negative count from the header line.
long long read_count(TokenScanner& tokens, const char* what, const std::string& file, int line) {
  std::string_view token;
  long long count = 0;
  if (!tokens.next(token))
    throw error_at_line(file, line,
                        std::string("expected the ") + what + " count after the OFF header (\"V F E\")");
  if (!parse_integer(token, count) || count < 0)
    throw error_at_line(
        file, line,
        std::string("the ") + what + " count " + quoted_token(token) + " is not a non-negative integer");
  return count;
}

/// One face line: "n i_1 ... i_n [color]".
std::vector<int> read_face(TokenScanner& tokens, const std::string& file, int line) {
  std::string_view token;
  long long n = 0;
  tokens.next(token);
  if (!parse_integer(token, n))
    throw error_at_line(file, line, "face size " + quoted_token(token) + " is not an integer");
  if (n < 3)
    throw error_at_line(file, line, "face has " + std::to_string(n) + " vertices (a face needs at least 3)");
  std::vector<int> face;
  face.reserve(static_cast<std::size_t>(n < 16 ? n : 16));
  for (long long i = 0; i < n; ++i) {
    long long index = 0;
    if (!tokens.next(token))
      throw error_at_line(file, line,
                          "face announces " + std::to_string(n) + " vertices, found " + std::to_string(i));
    if (!parse_integer(token, index))
      throw error_at_line(file, line, "vertex index " + quoted_token(token) + " is not an integer");
    if (index < -kMaxVertexIndex || index > kMaxVertexIndex)
      throw error_at_line(file, line, "vertex index " + std::string(token) + " is too large");
    face.push_back(static_cast<int>(index));
  }
  return face;
}

/// The header's vertex and face counts, and the line they are on.
struct OffCounts {
  long long vertices = 0, faces = 0;
  int line = 0;
};

/// Reads the optional header keyword and the "V F [E]" counts (same line or the next one).
OffCounts read_header(LineScanner& lines, TokenScanner& tokens, std::size_t file_size,
                      const std::string& file) {
  if (!next_content_line(lines, tokens))
    throw InputError(file + ": the file is empty (expected an OFF header)");
  TokenScanner after_keyword = tokens;
  std::string_view first;
  after_keyword.next(first);
  long long leading_count = 0;
  if (!parse_integer(first, leading_count)) {
    if (first.size() > 3 && first.substr(first.size() - 3) == "OFF" && !is_3d_off_keyword(first))
      throw error_at_line(file, lines.line_number(),
                          "OFF variant " + quoted_token(first) + " is not supported (use plain 3-D OFF)");
    if (!is_3d_off_keyword(first))
      throw error_at_line(file, lines.line_number(), "expected an OFF header, found " + quoted_token(first));
    tokens = after_keyword;
    TokenScanner rest = tokens;
    std::string_view token;
    if (!rest.next(token) && !next_content_line(lines, tokens))
      throw InputError(file + ": the file ends after the OFF header (expected \"V F E\" counts)");
  }
  OffCounts counts;
  counts.line = lines.line_number();
  counts.vertices = read_count(tokens, "vertex", file, counts.line);
  counts.faces = read_count(tokens, "face", file, counts.line);
  // Every vertex or face takes at least one byte, which bounds honest counts by the file size.
  const auto size = static_cast<long long>(file_size);
  if (counts.vertices > size || counts.faces > size || counts.vertices + counts.faces > size)
    throw error_at_line(file, counts.line,
                        "the header announces " + std::to_string(counts.vertices) + " vertices and " +
                            std::to_string(counts.faces) + " faces, more than a file of " +
                            std::to_string(file_size) + " bytes can hold (fix the counts)");
  if (counts.vertices > kMaxVertexIndex)
    throw error_at_line(file, counts.line, "too many vertices (" + std::to_string(counts.vertices) + ")");
  return counts;
}

}  // namespace

PolygonSoup read_off(std::string_view text, const std::string& file) {
  LineScanner lines(text, /*strip_comments=*/true);
  TokenScanner tokens{std::string_view()};
  const OffCounts counts = read_header(lines, tokens, text.size(), file);
  const long long n_vertices = counts.vertices, n_faces = counts.faces;
  const int counts_line = counts.line;
  const auto ends_early = [&](long long found, long long wanted, const char* what) {
    return InputError(file + ": the file ends after " + std::to_string(found) + " of the " +
                      std::to_string(wanted) + " " + what + " announced on line " +
                      std::to_string(counts_line));
  };
  VertexBuffer positions;
  positions.reserve(static_cast<std::size_t>(n_vertices));
  for (long long v = 0; v < n_vertices; ++v) {
    if (!next_content_line(lines, tokens)) throw ends_early(v, n_vertices, "vertices");
    positions.add(read_coordinates(tokens, file, lines.line_number()));
  }
  PolygonSoup soup;
  soup.faces.reserve(static_cast<std::size_t>(n_faces));
  for (long long f = 0; f < n_faces; ++f) {
    if (!next_content_line(lines, tokens)) throw ends_early(f, n_faces, "faces");
    soup.faces.push_back(read_face(tokens, file, lines.line_number()));
  }
  if (next_content_line(lines, tokens))
    throw error_at_line(file, lines.line_number(),
                        "unexpected data after the " + std::to_string(n_faces) + " faces announced on line " +
                            std::to_string(counts_line) + " (fix the counts)");
  soup.V = positions.matrix();
  return soup;
}

}  // namespace rq
