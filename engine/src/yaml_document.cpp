// The document side of yaml_reader.hpp: reading the file, checking its bytes, and taking the one
// YAML document out of it.
#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/eventhandler.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <sstream>
#include <system_error>

#include "tie/engine/text_file.hpp"
#include "tie/engine/yaml_reader.hpp"
#include "yaml_node.hpp"

namespace tie::input {
namespace {

// Throws unless the text is UTF-8 without NUL bytes or control characters other than tab,
// line feed and carriage return.
void checkBytes(const std::string& text, const Reporter& r) {
  int line = 1;
  const auto* s = reinterpret_cast<const unsigned char*>(text.data());
  const std::size_t size = text.size();
  for (std::size_t i = 0; i < size;) {
    const unsigned char c = s[i];
    if (c == '\n') ++line;
    if (c == 0) r.failAt(line, "", "not a text file (it contains a NUL byte)");
    if (c < 0x80) {
      if ((c < 0x20 && c != '\t' && c != '\n' && c != '\r') || c == 0x7f) {
        char buf[8];
        std::snprintf(buf, sizeof buf, "0x%02x", c);
        r.failAt(line, "",
                 std::string("not a text file (it contains the control character ") + buf + ")");
      }
      ++i;
      continue;
    }
    // Multi-byte sequence: length, minimum code point (no overlong forms), no surrogates.
    std::size_t len = 0;
    char32_t cp = 0, min = 0;
    if ((c & 0xe0) == 0xc0) {
      len = 2, cp = c & 0x1f, min = 0x80;
    } else if ((c & 0xf0) == 0xe0) {
      len = 3, cp = c & 0x0f, min = 0x800;
    } else if ((c & 0xf8) == 0xf0) {
      len = 4, cp = c & 0x07, min = 0x10000;
    }
    bool ok = len != 0 && i + len <= size;
    for (std::size_t k = 1; ok && k < len; ++k) {
      ok = (s[i + k] & 0xc0) == 0x80;
      cp = (cp << 6) | (s[i + k] & 0x3f);
    }
    ok = ok && cp >= min && cp <= 0x10ffff && !(cp >= 0xd800 && cp <= 0xdfff);
    if (!ok) r.failAt(line, "", "not a text file (it is not valid UTF-8)");
    i += len;
  }
}

// True if some line starts a YAML document ("---").
bool hasDocumentMarker(const std::string& text) {
  for (std::size_t pos = 0; pos < text.size();) {
    if (text.compare(pos, 3, "---") == 0) return true;
    pos = text.find('\n', pos);
    if (pos == std::string::npos) break;
    ++pos;
  }
  return false;
}

[[noreturn]] void failYaml(const Reporter& r, const YAML::Exception& e) {
  const int line = e.mark.line >= 0 ? e.mark.line + 1 : 0;
  // yaml-cpp stops a parse that recurses too deep (its DepthGuard) with the message "bad file".
  const bool too_deep = dynamic_cast<const YAML::DeepRecursion*>(&e) != nullptr;
  std::string what = "not valid YAML: " + (too_deep ? std::string("nested too deeply") : e.msg);
  if (e.mark.column >= 0) what += " (column " + std::to_string(e.mark.column + 1) + ")";
  r.failAt(line, "", what);
}

// The documents of a YAML stream, seen as parser events (no nodes are built).
class DocumentScan : public YAML::EventHandler {
 public:
  struct Document {
    YAML::Mark mark;
    bool empty = true;  // its root is an empty (null) node
  };
  std::vector<Document> documents;

  void OnDocumentStart(const YAML::Mark& mark) override { documents.push_back({mark, true}); }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override { content(); }
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t,
                const std::string&) override {
    content();
  }
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {
    content();
  }
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {
    content();
  }
  void OnMapEnd() override {}

 private:
  void content() {
    if (!documents.empty()) documents.back().empty = false;
  }
};

// The one document of the text (a null node if it is "~" or "---"); throws unless the text is
// valid YAML holding exactly one document, ignoring empty documents after it.
YAML::Node loadSingleDocument(const std::string& text, const Reporter& r,
                              const std::string& expected) {
  DocumentScan scan;
  try {
    // Not YAML::LoadAll: yaml-cpp 0.7 does not consume a ',' where the root node of a document
    // should start; it reports an empty document there again and again, and LoadAll never returns
    // (YAML::Load silently returns null). So scan a bounded number of documents and stop where
    // one starts at the same place as the one before.
    constexpr std::size_t kMaxDocuments = 64;
    std::istringstream in(text);
    YAML::Parser parser(in);
    while (scan.documents.size() < kMaxDocuments && parser.HandleNextDocument(scan)) {
      const auto& d = scan.documents;
      if (d.size() >= 2 && d[d.size() - 1].mark.pos == d[d.size() - 2].mark.pos) {
        const YAML::Mark& m = d.back().mark;
        const std::size_t pos = static_cast<std::size_t>(std::max(m.pos, 0));
        const std::string token = pos < text.size() ? printable(text.substr(pos, 1)) : "end";
        r.failAt(m.line + 1, "",
                 "not valid YAML: unexpected '" + token + "' (column " +
                     std::to_string(m.column + 1) + ")");
      }
    }
  } catch (const YAML::Exception& e) {
    failYaml(r, e);
  }
  auto& docs = scan.documents;
  if (docs.empty()) r.failAt(0, "", "empty file (expected " + expected + ")");
  // Empty documents after the first (a trailing "---") are harmless; anything else is not.
  while (docs.size() > 1 && docs.back().empty) docs.pop_back();
  if (docs.size() > 1) {
    const int line = docs[1].mark.line + 1;
    if (hasDocumentMarker(text)) {
      r.failAt(line, "", "holds " + std::to_string(docs.size()) + " YAML documents, expected one");
    }
    // yaml-cpp starts a new document where the top-level node ends, e.g. at a key indented
    // less than the first one or a mapping key after a top-level list.
    r.failAt(line, "",
             "not valid YAML: text after the end of the top-level node (check the indentation)");
  }
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    failYaml(r, e);
  }
}

}  // namespace

std::string readInputFile(const std::string& path, std::size_t max_bytes, const std::string& kind) {
  const Reporter r(path);
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    r.failAt(0, "", std::string("cannot open: ") + std::strerror(EISDIR));
  }
  std::FILE* file = std::fopen(path.c_str(), "rb");
  if (file == nullptr) r.failAt(0, "", std::string("cannot open: ") + std::strerror(errno));
  FileText in = readAll(file, max_bytes);
  std::fclose(file);
  if (in.read_errno != 0) {
    r.failAt(0, "", std::string("cannot read: ") + std::strerror(in.read_errno));
  }
  if (in.too_large) {
    r.failAt(0, "", "is larger than " + std::to_string(max_bytes >> 20) + " MiB; not " + kind);
  }
  return std::move(in.text);
}

Field parseYamlDocument(const std::string& text, const Reporter& r, const std::string& expected) {
  checkBytes(text, r);
  const YAML::Node root = loadSingleDocument(text, r, expected);
  return makeField(root, "", lineOfNode(root, 1));
}

}  // namespace tie::input
