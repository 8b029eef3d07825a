// The bad-input corpus (issue #16): every hand-made broken file in tests/hardening/corpus goes
// through the real reader it targets and must give bad input (never a crash, an exception or an
// internal error), a message naming the file, and the words corpus.tsv says it must contain.
// Rows: reader <TAB> file (relative to corpus/) <TAB> expected kind <TAB> message substring.
// The files are written by make_corpus.py; every file there must have a row (or be a fixture).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "cli/run_command.h"
#include "coif/core/result.h"
#include "coif/head/head_model.h"
#include "coif/imaging/image.h"
#include "coif/imaging/orientation_field_io.h"
#include "coif/io/cy_hair.h"
#include "coif/io/gltf.h"
#include "coif/io/usc_data.h"
#include "coif/project/project_io.h"
#include "coif/surfaces/templates.h"

namespace coif {
namespace {

namespace fs = std::filesystem;

const fs::path kCorpus = fs::path(COIF_SOURCE_DIR) / "tests/hardening/corpus";

struct Row {
  std::string reader, file, kind, substring;
  int line = 0;
};

std::vector<Row> read_rows() {
  std::vector<Row> rows;
  std::ifstream in(kCorpus.parent_path() / "corpus.tsv");
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> cols;
    std::stringstream ss(line);
    std::string c;
    while (std::getline(ss, c, '\t')) cols.push_back(c);
    if (cols.size() != 4) {
      ADD_FAILURE() << "corpus.tsv:" << n << ": expected 4 tab-separated columns, found "
                    << cols.size();
      continue;
    }
    rows.push_back({cols[0], cols[1], cols[2], cols[3], n});
  }
  return rows;
}

/// What a reader said: the error kind's name ("bad_input", "not_found", "ok"...) and message.
struct Outcome {
  std::string kind;
  std::string message;
};

const char* kind_name(ErrorKind k) {
  switch (k) {
    case ErrorKind::BadInput: return "bad_input";
    case ErrorKind::NotFound: return "not_found";
    case ErrorKind::Io: return "io";
    case ErrorKind::Cancelled: return "cancelled";
    default: return "internal";
  }
}

template <class R>
Outcome outcome(const R& r) {
  if (r) return {"ok", ""};
  return {kind_name(r.error().kind), r.error().message};
}

Outcome run_reader(const std::string& reader, const fs::path& path) {
  if (reader == "project") {
    Outcome o = outcome(project::load_project(path));
    // `coif check`'s collecting reader must find the same problem without crashing.
    const std::vector<project::Problem> all = project::check_project(path);
    const bool has_error = std::any_of(all.begin(), all.end(), [](const project::Problem& p) {
      return p.severity == project::Severity::Error;
    });
    if (o.kind != "ok" && !has_error) o.message += " [check_project found no error]";
    return o;
  }
  if (reader == "hair") return outcome(io::read_cy_hair(path));
  if (reader == "data") return outcome(io::read_usc_data(path));
  if (reader == "gltf") return outcome(io::read_gltf(path));
  if (reader == "photo") return outcome(imaging::load_image(path));
  if (reader == "field") return outcome(imaging::read_orientation_field(path));
  if (reader == "template") {
    // Reading checks the envelope; generating (as placing one in a project does) the params.
    auto def = surfaces::read_template_file(path);
    if (!def) return outcome(def);
    Outcome o = outcome(surfaces::generate_template(*def, {}, path.string()));
    return o;
  }
  if (reader == "head") {
    // A scalp is given, so the mesh itself is what is judged.
    head::ScalpSpec scalp;
    scalp.vertices = {0, 1, 2};
    return outcome(head::HeadModel::load(path, scalp));
  }
  if (reader == "check") {
    // The real command: exit 1 is bad input, the problems are on stderr.
    const test::CommandResult r = test::run_coif({"check", path.string()});
    const std::string kind = r.status == 0 ? "ok" : r.status == 1 ? "bad_input"
                                                                   : "exit " + std::to_string(r.status);
    return {kind, r.err};
  }
  return {"unknown reader " + reader, ""};
}

TEST(BadInputCorpus, EveryFileGivesItsMessage) {
  const std::vector<Row> rows = read_rows();
  ASSERT_GE(rows.size(), 50u) << "the corpus must hold at least 50 bad inputs";
  std::set<fs::path> listed;
  for (const Row& row : rows) {
    const fs::path path = (kCorpus / row.file).lexically_normal();
    listed.insert(path);
    SCOPED_TRACE("corpus.tsv:" + std::to_string(row.line) + " " + row.reader + " " + row.file);
    if (row.kind == "fixture") continue;  // a good file other rows refer to
    ASSERT_TRUE(fs::exists(path)) << "rerun tests/hardening/make_corpus.py";
    Outcome o;
    try {
      o = run_reader(row.reader, path);
    } catch (const std::exception& e) {
      ADD_FAILURE() << "the reader threw: " << e.what();
      continue;
    } catch (...) {
      ADD_FAILURE() << "the reader threw a non-standard exception";
      continue;
    }
    EXPECT_EQ(o.kind, row.kind) << "message: " << o.message;
    if (o.kind == "ok") continue;
    EXPECT_NE(o.message.find(row.substring), std::string::npos)
        << "expected the message to contain \"" << row.substring << "\"\nmessage: " << o.message;
    // The file is named (`coif check` names the project first, then the photo in its problem).
    const std::string named = path.filename().string();
    EXPECT_NE(o.message.find(named), std::string::npos)
        << "the message does not name the file\nmessage: " << o.message;
  }
  // Every file in the corpus is asserted somewhere.
  for (const auto& entry : fs::recursive_directory_iterator(kCorpus)) {
    if (!entry.is_regular_file()) continue;
    EXPECT_TRUE(listed.count(entry.path().lexically_normal()))
        << entry.path() << " has no row in corpus.tsv";
  }
}

}  // namespace
}  // namespace coif
