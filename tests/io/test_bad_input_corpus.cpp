// The bad-input corpus (issue #15): every scalar of every shipped model, muscle-set, controller and scenario file
// is replaced, one at a time, by each of a set of bad values, and the file's own loader (the one the `bioloco`
// command uses) runs on it. Each result is either a refusal, an InputError naming the file and a key, or a
// successful load (a value that is legitimately accepted, e.g. 0 for an offset); never another exception or a crash.
// The counts of each class are printed (docs/reliability.md) and a handful of accepted mutations of the walker
// model are simulated for 0.05 s.
//   ./build/tests/bioloco_tests --gtest_filter='BadInputCorpus*'
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <fstream>
#include <map>
#include <set>


#include "../support/TestFiles.h"
#include "bioloco/control/ControllerComposition.h"
#include "bioloco/io/InputError.h"
#include "bioloco/io/YamlNode.h"
#include "bioloco/muscle/MuscleSet.h"
#include "bioloco/optimization/ControllerOptimizer.h"
#include "bioloco/simulation/GaitSimulation.h"

namespace bioloco {
namespace {

namespace fs = std::filesystem;

const char* const kBadValues[] = {"nan", "inf", "-1", "0", "1e308", "1e-300", "not_a_number"};

/** A scalar of a file: its key path (YamlNode::path), its text as parsed, and where that text starts (1-based
 *  line and column). */
struct Scalar {
  std::string path, text;
  int line = 0, column = 0;
};

void collectScalars(const YamlNode& n, std::vector<Scalar>* out) {
  if (n.isMap()) {
    for (const std::string& k : n.keys()) collectScalars(n[k], out);
  } else if (n.isSequence()) {
    for (std::size_t i = 0; i < n.size(); ++i) collectScalars(n[i], out);
  } else if (n.isScalar()) {
    const std::string loc = n.location();  // FILE:LINE:COLUMN
    const std::size_t c2 = loc.rfind(':'), c1 = loc.rfind(':', c2 - 1);
    out->push_back({n.path(), n.asString(), std::stoi(loc.substr(c1 + 1, c2 - c1 - 1)), std::stoi(loc.substr(c2 + 1))});
  }
}

/** `text` with the scalar that starts at (line, column) replaced by `value`; "" when the scalar's text cannot be
 *  delimited (a multi-line or block scalar). */
std::string mutate(const std::string& text, const Scalar& s, const std::string& value) {
  const std::string& original = s.text;
  std::size_t at = 0;
  for (int l = 1; l < s.line; ++l) at = text.find('\n', at) + 1;
  at += s.column - 1;
  if (at >= text.size()) return "";
  std::size_t end = at;
  const char q = text[at];
  if (q == '"' || q == '\'') {
    end = at + 1;
    while (end < text.size() && text[end] != q && text[end] != '\n') end += text[end] == '\\' && q == '"' ? 2 : 1;
    if (end >= text.size() || text[end] != q) return "";
    ++end;
  } else {
    if (text.compare(at, original.size(), original) != 0) return "";
    end = at + original.size();
  }
  return text.substr(0, at) + value + text.substr(end);
}

enum class Outcome { kAccepted, kRefusedNamingKey, kRefusedNamingAnotherKey, kRefusedUnnamed, kOtherException };
const char* outcomeName(Outcome o) {
  switch (o) {
    case Outcome::kAccepted: return "accepted";
    case Outcome::kRefusedNamingKey: return "refused, naming the file and the key";
    case Outcome::kRefusedNamingAnotherKey: return "refused, naming the file and a related key";
    case Outcome::kRefusedUnnamed: return "refused, NOT naming the file and a key";
    case Outcome::kOtherException: return "another exception (a bug)";
  }
  return "?";
}

struct Corpus {
  std::map<Outcome, int> counts;
  std::map<std::string, std::map<Outcome, int>> countsByKind;
  std::vector<std::string> failures;          // unnamed refusals and other exceptions, with the message
  /** Accepted numeric mutations (0, -1, 1e-300) of the planar walker models: text and description. */
  std::vector<std::pair<std::string, std::string>> acceptedWalkerModels;
  std::set<std::string> seen;  // kind + key path already mutated
  std::vector<std::string> accepted;  // "FILE KEY = VALUE" of every accepted mutation (BIOLOCO_CORPUS_LIST prints them)
  std::vector<std::string> hugeAccepted;  // numeric keys that accept 1e308 (no upper bound declared)
  int skipped = 0, mutations = 0, repeated = 0, files = 0;
  std::map<std::string, double> wallByKind_s;
};

/** Loads a mutated file: its text, the name its messages must carry, and the folder its relative paths resolve
 *  against. */
using Loader = std::function<void(const std::string& text, const std::string& name, const std::string& dir)>;

/** The key with list indices dropped ("bodies[3].mass_kg" → "bodies[].mass_kg"): one schema key. */
std::string schemaKey(const std::string& path) {
  std::string k;
  for (std::size_t i = 0; i < path.size(); ++i) {
    k += path[i];
    if (path[i] == '[') i = path.find(']', i) - 1;
  }
  return k;
}

/** The shipped files of one kind: every scalar of a schema key not yet mutated, set to each bad value. */
void runKind(const std::string& kind, const std::string& folder, const Loader& load, Corpus* corpus) {
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<fs::path> files;  // by name, so that "the first file that has a key" is the same everywhere
  for (const auto& entry : fs::directory_iterator(test::sourcePath("models/" + folder)))
    if (entry.path().extension() == ".yaml") files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  for (const fs::path& file : files) {
    const std::string rel = (folder.empty() ? "" : folder + "/") + file.filename().string();
    const std::string name = file.string(), dir = file.parent_path().string();
    const std::string text = test::readFile(name);
    ++corpus->files;
    std::vector<Scalar> scalars;
    collectScalars(YamlNode::loadString(text, name), &scalars);
    for (const Scalar& s : scalars) {
      // Every key once per kind of file: the first file that has it (the shipped variants of a model, controller or
      // scenario share most keys; mutating each copy would repeat the same check).
      if (!corpus->seen.insert(kind + "\n" + schemaKey(s.path)).second) {
        ++corpus->repeated;
        continue;
      }
      for (const char* bad : kBadValues) {
        const std::string changed = mutate(text, s, bad);
        if (changed.empty() || s.text == bad) {
          ++corpus->skipped;
          continue;
        }
        ++corpus->mutations;
        Outcome o = Outcome::kAccepted;
        std::string message;
        try {
          load(changed, name, dir);
        } catch (const InputError& e) {
          message = e.what();
          const bool file = message.find(name) != std::string::npos;
          const std::size_t k = message.find("key '");
          const std::string key = k == std::string::npos ? "" : message.substr(k + 5, message.find('\'', k + 5) - k - 5);
          if (file && key == s.path) o = Outcome::kRefusedNamingKey;
          else if (file && !key.empty()) o = Outcome::kRefusedNamingAnotherKey;
          else o = Outcome::kRefusedUnnamed;
        } catch (const std::exception& e) {
          message = e.what();
          o = Outcome::kOtherException;
        }
        ++corpus->counts[o];
        ++corpus->countsByKind[kind][o];
        if (o == Outcome::kRefusedNamingAnotherKey && std::getenv("BIOLOCO_CORPUS_LIST"))
          std::printf("[corpus] related key: %s %s = %s: %s\n", rel.c_str(), s.path.c_str(), bad, message.c_str());
        if (o == Outcome::kRefusedUnnamed || o == Outcome::kOtherException)
          corpus->failures.push_back(rel + " " + s.path + " = " + bad + ": " + outcomeName(o) + ": " + message);
        if (o == Outcome::kAccepted) corpus->accepted.push_back(rel + " " + s.path + " = " + bad);
        // A number never becomes NaN or infinity silently (the free-form `provenance:` record is not input).
        const std::string value = bad;
        char* end = nullptr;
        std::strtod(s.text.c_str(), &end);
        const bool numeric = !s.text.empty() && *end == '\0';
        if (o == Outcome::kAccepted && numeric && s.path.rfind("provenance", 0) != 0) {
          if (value == "nan" || value == "inf")
            corpus->failures.push_back(rel + " " + s.path + " = " + bad + ": a number accepted NaN or infinity");
          if (value == "1e308") corpus->hugeAccepted.push_back(schemaKey(s.path));
        }
        if (o == Outcome::kAccepted && kind == "model" && rel.rfind("gh2010_walker", 0) == 0 &&
            (value == "0" || value == "-1" || value == "1e-300"))
          corpus->acceptedWalkerModels.push_back({changed, rel + " " + s.path + " = " + bad});
      }
    }
  }
  corpus->wallByKind_s[kind] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

TEST(BadInputCorpus, EveryScalarOfEveryShippedFileMutatedIsRefusedWithFileAndKeyOrAccepted) {
  const auto t0 = std::chrono::steady_clock::now();
  // The loaders from text (what loadModelDescription etc. run on a file's contents). A composition controller reads
  // its `include`d files relative to its own folder: it is written into a copy of that folder (links to the shipped
  // files), and the messages' scratch path is replaced by the shipped file's.
  const std::string mirror = test::freshOutputDir("bad_input_corpus");
  for (const auto& e : fs::directory_iterator(test::sourcePath("models/controllers")))
    fs::create_symlink(e.path(), fs::path(mirror) / e.path().filename());
  const std::string scratch = mirror + "/mutated_composition.yaml";
  Corpus corpus;
  runKind("model", "", [](const std::string& t, const std::string& n, const std::string& d) {
    parseModelDescription(t, n, d);
  }, &corpus);
  runKind("muscle set", "muscles", [](const std::string& t, const std::string& n, const std::string&) {
    parseMuscleSet(t, n);
  }, &corpus);
  runKind("controller", "controllers", [&](const std::string& t, const std::string& n, const std::string&) {
    if (t.find("bioloco-composition/1") == std::string::npos) return void(parseControllerSetup(t, n));
    std::ofstream(scratch) << t;
    try {
      loadControllerDescription(scratch);
    } catch (const InputError& e) {  // the scratch file stands for the shipped one
      fs::remove(scratch);
      std::string m = e.what();
      for (std::size_t at; (at = m.find(scratch)) != std::string::npos;) m.replace(at, scratch.size(), n);
      throw InputError(m);
    }
    fs::remove(scratch);
  }, &corpus);
  runKind("scenario", "scenarios", [](const std::string& t, const std::string& n, const std::string& d) {
    parseOptimizationScenario(t, n, d);
  }, &corpus);
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  std::printf("[corpus] %d files, %zu distinct keys, %d mutations (%zu bad values per key; %d skipped: the value "
              "already, or a block scalar; %d scalars of keys already mutated in another file) in %.1f s\n",
              corpus.files, corpus.seen.size(), corpus.mutations, std::size(kBadValues), corpus.skipped,
              corpus.repeated, wall_s);
  for (const auto& [kind, t] : corpus.wallByKind_s) std::printf("[corpus] %-10s %.1f s\n", kind.c_str(), t);
  for (const auto& [kind, counts] : corpus.countsByKind)
    for (const auto& [o, n] : counts) std::printf("[corpus] %-10s %-45s %6d\n", kind.c_str(), outcomeName(o), n);
  for (const auto& [o, n] : corpus.counts) std::printf("[corpus] %-10s %-45s %6d\n", "all", outcomeName(o), n);
  std::string huge;
  for (const std::string& k : corpus.hugeAccepted) huge += " " + k;
  std::printf("[corpus] %zu numeric keys accept 1e308 (declared without an upper bound):%s\n",
              corpus.hugeAccepted.size(), huge.c_str());
  for (const std::string& f : corpus.failures) ADD_FAILURE() << f;
  EXPECT_TRUE(corpus.hugeAccepted.empty()) << "numbers without an upper bound:" << huge;  // issue: bounded inputs
  if (std::getenv("BIOLOCO_CORPUS_LIST"))
    for (const std::string& a : corpus.accepted) std::printf("[corpus] accepted: %s\n", a.c_str());
  EXPECT_GT(corpus.counts[Outcome::kRefusedNamingKey], corpus.mutations / 2);

  // A handful of accepted mutations of the walker model still simulate (0.05 s): no crash, a known status.
  const ControllerDescription controller = loadControllerDescription(test::sourcePath("models/controllers/walk_1.25_default.yaml"));
  const std::size_t n = corpus.acceptedWalkerModels.size(), runs = std::min<std::size_t>(n, 5);
  ASSERT_GT(n, 0u);
  std::printf("[corpus] %zu accepted numeric mutations of the planar walkers; simulating %zu of them for 0.05 s\n", n,
              runs);
  for (std::size_t r = 0; r < runs; ++r) {
    const auto& [text, accepted] = corpus.acceptedWalkerModels[r * n / runs];
    try {
      const GaitSimulation sim(parseModelDescription(text, "gh2010_walker.yaml", test::sourcePath("models")), controller);
      SimulationOptions o;
      o.duration_s = 0.05;
      const SimulationSummary s = sim.run(o);
      EXPECT_TRUE(s.status == "ok" || s.status == "fell" || s.status == "unstable") << accepted << ": " << s.status;
      std::printf("[corpus] simulated %s: %s %s\n", accepted.c_str(), s.status.c_str(), s.reason.c_str());
    } catch (const InputError& e) {
      std::printf("[corpus] simulated %s: refused when built: %s\n", accepted.c_str(), e.what());
    }
  }
}

}  // namespace
}  // namespace bioloco
