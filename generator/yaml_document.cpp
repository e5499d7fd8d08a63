// yaml_document.cpp — one YAML document from a file's text, with guards for what yaml-cpp handles
// badly (depth, aliases, a parser that stops advancing).
#include "yaml_document.hpp"

#include <yaml-cpp/eventhandler.h>

#include <algorithm>
#include <map>
#include <optional>
#include <sstream>
#include <vector>

#include "description_text.hpp"
#include "diagnostic.hpp"

namespace mechgen::loader {

namespace {

// Collections nest at most this deep; a description needs fewer than ten levels.
constexpr int kMaxYamlDepth = 100;
// What the aliases of one file may repeat in all, in bytes of scalar text (an alias counts the
// whole of what it repeats, aliases in it included). yaml-cpp shares an aliased node, but the
// reader reads it once per alias: 2000 aliases of one 2000-character expression took 12 s, and
// aliases of aliases grow exponentially.
constexpr std::size_t kMaxAliasExpansion = std::size_t{1} << 20;

// Reads the documents as events before YAML::LoadAll builds them, to refuse what it handles badly:
// - yaml-cpp 0.7 never returns from YAML::LoadAll on a ',' outside a flow collection at the top
//   level of a document (",", "[a],", "\"x\","): the token is never consumed and LoadAll
//   collects empty documents until memory runs out (found by fuzz_description). The pass stops
//   where a document starts where the one before started.
// - yaml-cpp's own depth guard (about 500 levels) throws an exception whose message reads
//   "bad file"; collections nested deeper than kMaxYamlDepth are refused here first, at the
//   first one too deep.
// - aliases that repeat more than kMaxAliasExpansion bytes, at the alias that goes beyond.
class EventCheck : public YAML::EventHandler {
 public:
  static void check(const std::string& source, const std::string& file) {
    std::istringstream in(source);
    YAML::Parser parser(in);
    EventCheck events(file);
    std::optional<YAML::Mark> previous;
    while (true) {
      events.start_.reset();
      if (!parser.HandleNextDocument(events)) return;
      if (!events.start_) continue;
      if (previous && previous->pos == events.start_->pos) events.stuck(source);
      previous = events.start_;
    }
  }
  void OnDocumentStart(const YAML::Mark&) override { anchored_.clear(); }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& m, YAML::anchor_t anchor) override { node(m, anchor, 1); }
  void OnAlias(const YAML::Mark& m, YAML::anchor_t anchor) override;
  void OnScalar(const YAML::Mark& m, const std::string&, YAML::anchor_t anchor,
                const std::string& value) override {
    node(m, anchor, value.size() + 1);
  }
  void OnSequenceStart(const YAML::Mark& m, const std::string&, YAML::anchor_t anchor,
                       YAML::EmitterStyle::value) override {
    open(m, anchor);
  }
  void OnSequenceEnd() override { close(); }
  void OnMapStart(const YAML::Mark& m, const std::string&, YAML::anchor_t anchor,
                  YAML::EmitterStyle::value) override {
    open(m, anchor);
  }
  void OnMapEnd() override { close(); }

 private:
  explicit EventCheck(const std::string& file) : file_(file) {}
  Mark at(const YAML::Mark& m) const { return {file_, m.line + 1, m.column + 1}; }
  void first(const YAML::Mark& m) {
    if (!start_) start_ = m;
  }
  // A scalar, a null or an alias of `size` bytes: counted in the collection it is in.
  void node(const YAML::Mark& m, YAML::anchor_t anchor, std::size_t size) {
    first(m);
    if (anchor) anchored_[anchor] = size;
    if (!open_.empty()) open_.back().size += size;
  }
  void open(const YAML::Mark& m, YAML::anchor_t anchor) {
    first(m);
    if (open_.size() >= static_cast<std::size_t>(kMaxYamlDepth))
      throw DescriptionError(at(m), "YAML nests deeper than " + std::to_string(kMaxYamlDepth) +
                                        " levels");
    open_.push_back({anchor, 1});
  }
  void close() {
    const Collection c = open_.back();
    open_.pop_back();
    node(YAML::Mark(), c.anchor, c.size);
  }
  [[noreturn]] void stuck(const std::string& source) const {
    const auto pos = static_cast<std::size_t>(std::max(start_->pos, 0));
    const bool comma = pos < source.size() && source[pos] == ',';
    throw DescriptionError(at(*start_),
                           comma ? "invalid YAML: ',' outside a flow collection ([...] or {...})"
                                 : "invalid YAML: the parser cannot go on from here");
  }
  struct Collection {
    YAML::anchor_t anchor;  // 0: none
    std::size_t size;       // of the scalars in it so far, aliases expanded
  };
  const std::string& file_;
  std::optional<YAML::Mark> start_;  // of the current document's first node
  std::vector<Collection> open_;     // the collections open, outermost first
  std::map<YAML::anchor_t, std::size_t> anchored_;  // anchor -> size of its node
  std::size_t repeated_ = 0;                        // what the aliases repeat, in all
};

void EventCheck::OnAlias(const YAML::Mark& m, YAML::anchor_t anchor) {
  auto it = anchored_.find(anchor);
  const std::size_t size = it == anchored_.end() ? 1 : it->second;
  repeated_ += size;
  if (repeated_ > kMaxAliasExpansion)
    throw DescriptionError(at(m), "YAML aliases repeat more than " +
                                      std::to_string(kMaxAliasExpansion >> 20) +
                                      " MiB of text in all");
  node(m, 0, size);
}

}  // namespace

YAML::Node load_yaml(const std::string& text, const std::string& file, std::string& source,
                     const std::string& expected, const std::string& one) {
  check_text(file, text);
  // A UTF-8 byte order mark: yaml-cpp skips it without counting it in its marks' positions.
  source = text.rfind("\xEF\xBB\xBF", 0) == 0 ? text.substr(3) : text;
  std::vector<YAML::Node> documents;
  try {
    EventCheck::check(source, file);
    documents = YAML::LoadAll(source);
  } catch (const YAML::Exception& e) {
    Mark m{file, 1, 1};
    if (e.mark.line >= 0) m = {file, e.mark.line + 1, e.mark.column + 1};
    // yaml-cpp reports a tab in indentation as some later structural error; name the tab.
    std::size_t line_start = 0;
    for (int line = 1; line <= m.line && line_start < source.size(); ++line) {
      auto indent_end = source.find_first_not_of(" \t", line_start);
      auto tab = source.find('\t', line_start);
      if (tab != std::string::npos && tab < indent_end)
        throw DescriptionError({file, line, static_cast<int>(tab - line_start) + 1},
                               "invalid YAML: tabs cannot indent; use spaces");
      auto newline = source.find('\n', line_start);
      if (newline == std::string::npos) break;
      line_start = newline + 1;
    }
    throw DescriptionError(m, "invalid YAML: " + e.msg);
  }
  if (documents.empty() || documents[0].IsNull())
    // At 1:1, where the missing document would begin: this comes from the text, and every error
    // the text causes has a position (the fuzzers hold the loader to it).
    throw DescriptionError({file, 1, 1}, "file is empty: expected " + expected);
  if (documents.size() > 1) {
    auto m = documents[1].Mark();
    throw DescriptionError(
        m.line >= 0 ? Mark{file, m.line + 1, m.column + 1} : Mark{file, 1, 1},
        "file holds " + std::to_string(documents.size()) + " YAML documents; " + one + " is one");
  }
  return documents[0];
}

}  // namespace mechgen::loader
