// Design-of-experiment sweeps (thesis figures 6.5, 6.8): every combination of
// the varied factors' values, for every requested type, evaluated (the slice measure and the
// reachable rotation's certified upper bound). Points are numbered in a fixed order so that a
// sweep split into shards (--shard I/N: the points whose number is I mod N) and merged again is
// the same sweep, byte for byte.
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "synth/io/field_style.hpp"
#include "synth/spec/spec.hpp"

namespace vj {

struct SweepFactor {
  std::string name;            // "radius", "theta" [deg], "ch1", "ch2" [mm]
  std::vector<double> values;
};

// "radius=0.02:0.2:10" -> radius, 10 values from 0.02 to 0.2; InputError naming the option otherwise.
SweepFactor parse_vary(const std::string& text);
// What is wrong with a factor given as its values (the Python module's vary={name: values}):
// an unknown name, no values or more than kMaxSweepValues, a value not finite, theta
// outside the spec's 1 to 89 degrees, a width outside 0.001 to 100000 or a radius outside 0 to
// 100000 [mm]. `field` names it in the messages.
std::vector<std::string> factor_problems(const SweepFactor& f, const std::string& field);

// The sweep's limits (README, "Limits"): values per factor, and points in all (types x values).
constexpr long kMaxSweepValues = 10000;
constexpr long kMaxSweepPoints = 1000000;
// Points one run (one shard) may take: about the work limit's worth of evaluations (a point is
// about 3e6 contact-edge tests); a larger sweep is split with --shard I/N.
constexpr long kMaxSweepPointsPerRun = 10000;
// Worker threads a sweep may ask for (-j, Python threads); a run starts no more than it has points.
constexpr int kMaxSweepThreads = 64;
// Points of a sweep over `types` types, or kMaxSweepPoints + 1 when it has more (no overflow).
long sweep_point_count(const std::vector<SweepFactor>& factors, std::size_t types);

struct SweepPoint {
  long index = 0;
  std::string type;
  std::vector<double> values;  // one per factor
  bool built = false, blocked = false, escapes = false;
  double rotation_deg = 0.0;   // slice measure
  double reachable_upper_deg = 0.0;
};

// A sweep as a caller asks for it, checked before any work (the CLI's options, Python's keywords).
struct SweepRequest {
  std::vector<SweepFactor> factors;
  std::vector<std::string> types;  // each once, each synthesizable
  int shard = 0, shards = 1;       // run the points whose number is shard mod shards
  int threads = 1;
  bool optimize = false;
  // Every problem, fields spelled as `style` does ("--types" or "types", ...).
  std::vector<std::string> problems(FieldStyle style) const;
};

// Runs the points of shard `shard` of `shards` on `threads` threads; `progress(done, total)`.
// optimize: synthesize every point (the varied values fixed, the rest free as the spec says)
// instead of evaluating the nominal design.
std::vector<SweepPoint> run_sweep(const Spec& spec, const std::vector<std::string>& types,
                                  const std::vector<SweepFactor>& factors, int shard, int shards, int threads,
                                  const std::function<void(long, long)>& progress, bool optimize = false);

// Which sweep a row belongs to, carried on every row (columns sweep_id, sweep_points) so that
// merge can tell shards of different sweeps apart and see a missing shard.
struct SweepIdentity {
  std::string id;   // 16 hex digits: FNV-1a 64 of the spec (canonical JSON), factors, types, mode
  long points = 0;  // points of the whole sweep, every shard together
};
SweepIdentity sweep_identity(const std::string& canonical_spec, const std::vector<SweepFactor>& factors,
                             const std::vector<std::string>& types, bool optimize);

std::string sweep_csv(const std::vector<SweepFactor>& factors, const std::vector<SweepPoint>& points,
                      const SweepIdentity& identity);
// Joins shard CSVs into one, rows in point order. InputError (naming the file and line) on a
// header mismatch, a row that is not one of the header's shape, rows of different sweeps, a
// repeated point, or points missing (a shard left out).
std::string merge_csv(const std::vector<std::string>& texts, const std::vector<std::string>& names);
// An SVG heat map (two factors) or main-effect plot (one factor per panel) of one type's points.
std::string sweep_chart_svg(const std::vector<SweepFactor>& factors, const std::vector<SweepPoint>& points,
                            const std::string& type);

}  // namespace vj
