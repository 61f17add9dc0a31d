// A seeded mutation fuzzer for vjsynth's readers (issues 11 and 21): the spec reader, the
// geometry-file reader, the sweep-shard merger and the DXF profile reader. Each input is a corpus file (the project's own specs, the
// A.2 geometry, a sweep's shards) mutated a few times by byte flips, deletions, duplications,
// splices and tokens that have broken readers before (deep nesting, 1e400, NUL, long strings).
// A reader must either accept an input or throw InputError; anything else (another exception, a
// crash, a sanitizer report) fails the run, and the input is written to fuzz-failure-<n>.bin.
//
// The DXF reader's corpus is files other programs made (tests/dxf_corpus: AutoCAD, BricsCAD, a
// Leica laser meter, dxflib, ...) and vjsynth's own export; its mutations also work pair by pair
// (a value set to nan, inf, 1e400, a huge count or text; a pair removed or repeated). Where a
// second method exists the answer is checked too (a differential rule, so a value read wrong
// fails): a joint of a random family, exported to DXF and read back, evaluates to the geometry
// file's own rotation within 1e-7 rad (the slice measure's stated accuracy: the export clips the
// walls around the joint, and the new wall ends move the measure's samples by up to 2.5e-8 rad).
//
//   vj_fuzz [--iterations N] [--seed S] [--target spec|geometry|shards|dxf|all] [--dxf-corpus DIR] SPEC_DIR
//
// The test suite runs a short run (FuzzReadersShort); README, "Fuzzing", gives the longer one.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "cad/dxf_pairs.hpp"
#include "cad/dxf_read.hpp"
#include "cad/dxf_write.hpp"
#include "objectives/evaluate.hpp"
#include "objectives/reachable.hpp"
#include "objectives/work_meter.hpp"
#include "synth/io/geometry_file.hpp"
#include "synth/joints/registry.hpp"
#include "synth/io/input_error.hpp"
#include "synth/joints/p2p2.hpp"
#include "synth/search/sweep.hpp"
#include "synth/spec_file/read_spec.hpp"

namespace fs = std::filesystem;
using namespace vj;

namespace {

const std::vector<std::string> kTokens = {
    "[", "]", "{", "}", "\"", ",", ":", "1e400", "-1e400", "-0", "NaN", "null", "true", "0", "1e9", "1e10",
    "-1", "\"\\u0000\"", "1e-320", "\"<img src=x onerror=alert(1)>\"", "\"P2P2\"", "\"circle\"", "\"square\"",
    "\\", "\n", "\xff\xfe", "9999999999999999999999", "0.5", "90", "89", "[0,0]", "[1e240,0]", "{\"x\":1}"};

struct Mutator {
  std::mt19937_64 rng;
  std::size_t below(std::size_t n) { return n == 0 ? 0 : std::uniform_int_distribution<std::size_t>(0, n - 1)(rng); }

  // A field-level mutation of a pristine corpus entry: one leaf of the JSON set to an extreme or
  // wrongly typed value, so that the validators behind the parser are reached.
  std::string mutate_field(const std::string& s) {
    nlohmann::json j = nlohmann::json::parse(s, nullptr, false);
    if (j.is_discarded() || !j.is_object()) return s;
    nlohmann::json flat = j.flatten();
    if (flat.empty()) return s;
    auto it = flat.begin();
    std::advance(it, static_cast<long>(below(flat.size())));
    static const std::vector<nlohmann::json> values = {
        0, -1, 1e308, -1e308, 5e-324, 1e-15, 1e9, 1e10, 90, 89.999, "", std::string(200, 'x'), nullptr, true,
        nlohmann::json::array(), nlohmann::json::object(), {1e240, 0}, "P2P2", "P9", std::string("a\0b", 3), 2097152};
    const bool deep = below(6) == 0;  // or a value nested deep: balanced, so it still parses
    it.value() = deep ? nlohmann::json("\x01DEEP\x01") : values[below(values.size())];
    if (!deep && below(4) == 0) flat.erase(it);  // or a field gone
    try {
      std::string out = flat.unflatten().dump();
      if (deep) {
        const std::size_t d = below(2) ? 60 + below(10) : 50000 + below(150000);
        const std::string nested = std::string(d, '[') + std::string(d, ']');
        const std::string mark = nlohmann::json("\x01DEEP\x01").dump();
        out.replace(out.find(mark), mark.size(), nested);
      }
      return out;
    } catch (const nlohmann::json::exception&) {
      return s;
    }
  }

  std::string mutate(std::string s, const std::vector<std::string>& corpus) {
    if (below(2) == 0) {
      s = mutate_field(s);
      if (below(2) == 0) return s;
    }
    const int rounds = 1 + static_cast<int>(below(4));
    for (int r = 0; r < rounds; ++r) {
      const std::size_t at = below(s.size() + 1);
      switch (below(7)) {
        case 0:  // flip a byte
          if (!s.empty()) s[below(s.size())] = static_cast<char>(below(256));
          break;
        case 1:  // insert a token
          s.insert(at, kTokens[below(kTokens.size())]);
          break;
        case 2: {  // delete a range
          const std::size_t n = below(std::min<std::size_t>(64, s.size() - std::min(at, s.size()) + 1));
          s.erase(std::min(at, s.size()), n);
          break;
        }
        case 3: {  // duplicate a range
          if (s.empty()) break;
          const std::size_t from = below(s.size()), n = below(std::min<std::size_t>(256, s.size() - from) + 1);
          s.insert(at, s.substr(from, n));
          break;
        }
        case 4: {  // splice another corpus entry's tail
          const std::string& o = corpus[below(corpus.size())];
          s = s.substr(0, at) + o.substr(below(o.size() + 1));
          break;
        }
        case 5: {  // nesting, deep or about the limit, balanced
          const std::size_t depth = below(2) ? 60 + below(10) : 50000 + below(150000);
          s.insert(at, std::string(depth, '[') + std::string(depth, ']'));
          break;
        }
        case 6: {  // change a number's digits
          const std::size_t d = s.find_first_of("0123456789", at);
          if (d != std::string::npos) s.replace(d, 1, kTokens[7 + below(6)]);
          break;
        }
      }
    }
    return s;
  }
};

// Pair by pair: one DXF value replaced by a token that broke readers, or a pair removed or repeated.
std::string mutate_dxf_pair(const std::string& s, Mutator& m) {
  static const std::vector<std::string> values = {"nan", "inf", "-inf", "1e400", "-1", "0", "2147483648", "999999999", "1e20",
                                                  "-1e20", "", "abc", std::string(2000, 'x'), "1e-320", "3", "65535"};
  std::vector<std::string> lines;
  std::stringstream ss(s);
  for (std::string l; std::getline(ss, l);) lines.push_back(l);
  if (lines.size() < 4) return s;
  const std::size_t pair = m.below(lines.size() / 2) * 2;
  switch (m.below(3)) {
    case 0: lines[pair + 1] = values[m.below(values.size())]; break;
    case 1: lines.erase(lines.begin() + static_cast<long>(pair), lines.begin() + static_cast<long>(pair) + 2); break;
    default: lines.insert(lines.begin() + static_cast<long>(pair), {lines[pair], lines[pair + 1]}); break;
  }
  std::string out;
  for (const std::string& l : lines) out += l + "\n";
  return out;
}

// The layers a DXF's entities name (group 8), for the reader's --layer.
std::vector<std::string> layers_of(const std::string& text) {
  std::vector<std::string> out;
  try {
    for (const DxfPair& p : scan_dxf_pairs(text, "corpus"))
      if (p.code == 8 && std::find(out.begin(), out.end(), p.value) == out.end()) out.push_back(p.value);
  } catch (const InputError&) {
  }
  if (out.empty()) out.push_back("0");
  return out;
}

// A joint of a random synthesizable family with random parameters near A.2's, or nothing when
// the generator refuses them.
bool random_joint(Mutator& m, GeometryFile& g) {
  const std::vector<const JointFamily*> fams = synthesizable_families();
  const JointFamily* f = fams[m.below(fams.size())];
  JointParams p;
  p.theta = (30.0 + static_cast<double>(m.below(56))) * 3.14159265358979 / 180.0;
  p.ch1 = 0.5 + 0.1 * static_cast<double>(m.below(15));
  p.ch2 = 0.5 + 0.1 * static_cast<double>(m.below(15));
  p.radius = 0.05 + 0.01 * static_cast<double>(m.below(15));
  try {
    g = make_joint(f->name, f->synthesis_variation, p);
    return true;
  } catch (const InputError&) {
    return false;
  }
}

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Sweep shards of a small sweep, as `vjsynth sweep --shard` writes them.
std::vector<std::string> shard_corpus() {
  const SweepFactor f = parse_vary("radius=0.5:2.5:4");
  const SweepIdentity id{"0123456789abcdef", 8};
  std::vector<std::string> parts(2);
  for (int s = 0; s < 2; ++s) {
    std::vector<SweepPoint> pts;
    for (long k = s; k < 8; k += 2) {
      SweepPoint p;
      p.index = k;
      p.type = k < 4 ? "P2P2" : "P1P1";
      p.values = {f.values[static_cast<std::size_t>(k % 4)]};
      p.built = true;
      p.rotation_deg = 1.0 + 0.1 * static_cast<double>(k);
      pts.push_back(p);
    }
    parts[static_cast<std::size_t>(s)] = sweep_csv({f}, pts, id);
  }
  return parts;
}

}  // namespace

int main(int argc, char** argv) {
  long iterations = 2000;
  unsigned long long seed = 1;
  std::string target = "all", spec_dir, dxf_dir;
  const char* usage = "usage: vj_fuzz [--iterations N] [--seed S] [--target spec|geometry|shards|dxf|all] [--dxf-corpus DIR] SPEC_DIR\n";
  for (int k = 1; k < argc; ++k) {
    const std::string a = argv[k];
    if (a == "--help" || a == "-h") {
      std::printf("%s", usage);
      return 0;
    }
    if (a == "--iterations" && k + 1 < argc) iterations = std::atol(argv[++k]);
    else if (a == "--seed" && k + 1 < argc) seed = std::strtoull(argv[++k], nullptr, 10);
    else if (a == "--target" && k + 1 < argc) target = argv[++k];
    else if (a == "--dxf-corpus" && k + 1 < argc) dxf_dir = argv[++k];
    else if (a.rfind("-", 0) == 0 || !spec_dir.empty()) {
      std::fprintf(stderr, "vj_fuzz: unexpected argument \"%s\"\n%s", a.c_str(), usage);
      return 2;
    } else spec_dir = a;
  }
  std::error_code ec;
  const std::vector<std::string> targets = {"spec", "geometry", "shards", "dxf", "all"};
  if (spec_dir.empty() || iterations < 1 || !fs::is_directory(spec_dir, ec) || (!dxf_dir.empty() && !fs::is_directory(dxf_dir, ec)) ||
      std::find(targets.begin(), targets.end(), target) == targets.end()) {
    std::fprintf(stderr, "vj_fuzz: expected a spec directory, N >= 1, a known target and an existing --dxf-corpus\n%s", usage);
    return 2;
  }
  std::vector<std::string> specs, geometries;
  for (const auto& e : fs::directory_iterator(spec_dir))
    if (e.path().extension() == ".json") specs.push_back(read(e.path()));
  geometries.push_back(geometry_to_json(make_p2p2(a2_params())).dump(2));
  {  // the same joint with shaped contacts (issue 24): a capsule, a rounded triangle, a square, a crescent
    GeometryFile shaped = make_p2p2(a2_params());
    const std::vector<std::vector<Vec2>> polys = {{{-0.02, 0.0}, {0.02, 0.0}},
                                                  {{-0.03, -0.02}, {0.03, -0.02}, {0.0, 0.03}},
                                                  {{-0.02, -0.02}, {0.02, -0.02}, {0.02, 0.02}, {-0.02, 0.02}},
                                                  {{-0.03, 0.0}, {0.0, 0.02}, {0.03, 0.0}, {0.0, 0.01}}};
    for (std::size_t k = 0; k < shaped.joint.contacts.size(); ++k) shaped.joint.contacts[k].shape = RoundedPolygon{polys[k % 4], 0.06};
    geometries.push_back(geometry_to_json(shaped).dump(2));
  }
  const std::vector<std::string> shards = shard_corpus();
  std::vector<std::string> dxfs = {dxf_text(make_p2p2(a2_params()).joint, "")};
  if (!dxf_dir.empty())
    for (const auto& e : fs::directory_iterator(dxf_dir))
      if (e.path().extension() == ".dxf" || e.path().extension() == ".DXF") dxfs.push_back(read(e.path()));
  std::vector<std::vector<std::string>> dxf_layers;
  for (const std::string& d : dxfs) dxf_layers.push_back(layers_of(d));

  Mutator m{std::mt19937_64(seed)};
  long accepted = 0, refused = 0, failures = 0;
  const auto t0 = std::chrono::steady_clock::now();
  auto fail = [&](const std::string& input, const std::string& what) {
    const std::string name = "fuzz-failure-" + std::to_string(failures++) + ".bin";
    std::ofstream(name, std::ios::binary) << input;
    std::fprintf(stderr, "FAILURE (%s): %s; input written to %s\n", target.c_str(), what.c_str(), name.c_str());
  };
  for (long it = 0; it < iterations; ++it) {
    const int which = target == "spec"       ? 0
                      : target == "geometry" ? 1
                      : target == "shards"   ? 2
                      : target == "dxf"      ? 3
                                             : static_cast<int>(it % 4);
    std::string input;
    try {
      if (which == 0) {
        input = m.mutate(specs[m.below(specs.size())], specs);
        parse_spec(input, "fuzz.json");
      } else if (which == 1) {
        input = m.mutate(geometries[m.below(geometries.size())], geometries);
        const GeometryFile g = parse_geometry(input, "fuzz.json");
        parse_geometry(geometry_to_json(g).dump(), "again.json");  // what reads must write and read back
        // A shaped joint that reads is evaluated too, under a small work limit: no crash, no hang.
        bool shaped = false;
        for (const Contact& c : g.joint.contacts) shaped = shaped || !as_circle(c.shape);
        if (shaped && it % 10 == 0) {
          const CommandWorkLimit limit(200000000);
          try {
            const Evaluation ev = evaluate_exact(g.joint);
            reachable_rotation(g.joint, ev);
          } catch (const WorkLimitExceeded&) {
          }
        }
      } else if (which == 3) {
        if (it % 50 == 0) {  // the differential rule: a joint, its DXF, read back, evaluate alike
          GeometryFile g;
          if (random_joint(m, g)) {
            input = dxf_text(g.joint, "");
            std::ofstream("fuzz-input.dxf", std::ios::binary) << input;
            Joint back = g.joint;
            back.walls = read_walls_dxf("fuzz-input.dxf", "STATIONARY_LINK", 1e-6).walls;
            const double a = evaluate_exact(g.joint).max_rotation, b = evaluate_exact(back).max_rotation;
            // Within the slice measure's stated accuracy away from A.2 (docs/evaluator.md).
            if (!(std::fabs(a - b) <= 1e-7)) {
              char w[200];
              std::snprintf(w, sizeof w, "read back from its DXF, the %s joint turns %.17g rad, not %.17g",
                            g.generator.value("type", std::string("?")).c_str(), b, a);
              fail(input, w);
            }
          }
        }
        const std::size_t k = m.below(dxfs.size());
        input = m.below(2) ? mutate_dxf_pair(dxfs[k], m) : m.mutate(dxfs[k], dxfs);
        if (m.below(3) == 0) input = mutate_dxf_pair(input, m);
        std::ofstream("fuzz-input.dxf", std::ios::binary) << input;
        const std::vector<std::string>& layers = dxf_layers[k];
        DxfReadOptions ro;
        ro.layer = layers[m.below(layers.size())];
        ro.chord_tol = m.below(2) ? 1e-3 : 1e-9;
        ro.arcs = m.below(2) == 0;  // arcs kept as arcs, as for circle contacts
        for (const Wall& w : read_walls_dxf("fuzz-input.dxf", ro).walls) {
          // A wall with arcs: a bulge per edge, each within a half circle (what the evaluator assumes).
          bool ok = w.bulges.empty() || w.bulges.size() == w.edge_count();
          for (double b : w.bulges) ok = ok && std::fabs(b) <= 1.0;
          if (!ok) fail(input, "a wall read with " + std::to_string(w.bulges.size()) + " bulges for " + std::to_string(w.edge_count()) + " edges, or one beyond [-1, 1]");
        }
      } else {
        std::vector<std::string> parts = shards;
        const std::size_t k = m.below(parts.size());
        parts[k] = m.mutate(parts[k], shards);
        input = parts[k];
        merge_csv(parts, {"a.csv", "b.csv"});
      }
      ++accepted;
    } catch (const InputError&) {
      ++refused;
    } catch (const std::exception& e) {
      fail(input, std::string("an exception that is not InputError: ") + e.what());
    } catch (...) {
      fail(input, "an unknown exception");
    }
  }
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("vj_fuzz: %ld inputs (seed %llu, target %s): %ld accepted, %ld refused with InputError, %ld failures, %.2f s\n",
              iterations, seed, target.c_str(), accepted, refused, failures, secs);
  return failures == 0 ? 0 : 1;
}
