// The steps of synthesize() (synth/search/synthesize.hpp), each a function of its own so that it
// can be read and tested alone; synthesize() only orders them and fills the result:
//   1. proved_impossible: the family's certificate that no design exists (then no search);
//   2. nominal_start: where every chain starts, the nominal design with load-sized radii;
//   3. search_chains: the search, two seeded chains side by side (search_chains.cpp);
//   4. recheck: the result re-read from its geometry file and every constraint checked again;
//   5. explain_none_found: what the least violating design breaks, and advice re-checked on it.
// A design is rated by synth/search/assessment.hpp.
#pragma once
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "synth/io/geometry_file.hpp"
#include "synth/joints/family.hpp"
#include "synth/search/assessment.hpp"
#include "synth/search/synthesize.hpp"

namespace vj::synthesis {

// Where every chain starts: the nominal design, assessed once.
struct Start {
  std::vector<DesignVariable> vars;  // a radius per contact
  std::vector<double> x;             // the nominal design vector
  Assessment nominal;
};

// What one chain found.
struct Chain {
  Trial best;
  std::vector<double> best_x;
  int evaluations = 0;  // the chain's own, the nominal's not counted
  Termination termination = Termination::converged;  // the last stage's; converged with nothing to search
  bool searched = false;
  std::string message;
  std::vector<std::string> lines;  // its progress lines
};

// Progress lines, said as they come.
using Say = std::function<void(const std::string&)>;

// Step 1. The family's closed-form certificate that no design exists in the spec's box
// (family.no_design): said, with the changes that admit one; nullopt when it has none to give.
std::optional<NoDesign> proved_impossible(const Spec& spec, const JointFamily& family);

// Step 2. Where every chain starts. Nominal radii: the load-derived minimum at the nominal
// geometry (iterated: the forces depend on where the contacts sit, which depends on the radii),
// with 0.1% to spare, within bounds. All radii start equal, at the largest contact's need: with
// statically indeterminate pairs the load moves between contacts as their radii change, and a
// common radius is the stable start.
Start nominal_start(const Spec& spec, const JointFamily& family);

// Step 3. The search. Two chains with their own seeds share the budget and run side by side (the
// machines have two cores; the count is fixed, so a result does not depend on the machine): the
// better result is kept, the first chain's on a tie. Multistart is what the search needs most: at
// 120 evaluations in one chain, 4 of 8 seeds of P1P1 on specs/push_only.json came within 0.02 deg
// of the best design 12,000 evaluations find, in two chains of 120 5 of 8 (docs/synthesis.md, "Two
// chains"). `evaluations` counts the chains' too.
Chain search_chains(const Spec& spec, const JointFamily& family, const Start& start, int& evaluations, const Say& say);

// Step 4. The result re-read from its geometry file and every constraint checked again on it
// (what summary.json reports), with what its play costs. False when no design the search rated
// could be built for this spec (its ranges leave the family no room): `res` says so.
bool recheck(const Spec& spec, const JointFamily& family, const JointParams& p, SynthResult& res, Assessment& a,
             std::optional<GeometryFile>& zero_play);

// Step 5. No valid design found: what the least violating design breaks, in words, and the spec
// changes under which it meets every constraint (each re-checked on it; synth/search/advice.hpp).
void explain_none_found(const Spec& spec, const JointFamily& family, const Start& start, const std::vector<double>& x,
                        const Assessment& a, SynthResult& res);

// The broken checks for the message: a yes/no check by its name, a measured one with its numbers.
std::string violated_words(const std::vector<ConstraintCheck>& checks);

}  // namespace vj::synthesis
