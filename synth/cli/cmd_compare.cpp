// `vjsynth compare SPEC [-o DIR]`: synthesize every requested type and compare them. Writes
// DIR/comparison.{md,json} and DIR/report.html; for each valid type the files `synth` writes,
// DIR/<type>/{geometry.json, summary.json, profile.csv, drawing.svg}; and the recommended type's
// CAD profiles, DIR/<type>/joint.dxf (mm), so the chosen joint goes straight to CAD.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <sstream>

#include <unistd.h>
#include <memory>

#include "synth/io/atomic_file.hpp"
#include "synth/io/input_error.hpp"
#include "synth/io/output_set.hpp"
#include "synth/cli/commands.hpp"
#include "synth/search/compare.hpp"
#include "cad/dxf_write.hpp"
#include "synth/output/type_outputs.hpp"
#include "synth/output/report/report_html.hpp"
#include "synth/spec_file/read_spec.hpp"

namespace vj::cli {

namespace {
// Every file one comparison writes under its directory (relative paths).
std::vector<std::string> compare_files(const Spec& spec) {
  std::vector<std::string> files = {"comparison.md", "comparison.json", "report.html"};
  for (const std::string& t : spec.types) {
    for (std::string& f : type_output_files(t, spec)) files.push_back(std::move(f));
    files.push_back(t + "/joint.dxf");  // written for the recommended type, which is known only after the work
  }
  return files;
}

struct Compared {
  std::vector<SynthResult> results;
  std::vector<ComparisonRow> rows;
  std::string md, dxf;
};

// Synthesizes and compares the spec's types, and writes the comparison into `out`.
Compared compare_into(const Spec& spec, OutputSet& out, const Progress& progress) {
  Compared c;
  c.results = synthesize_all(spec, progress);
  c.rows = compare_types(spec, c.results);
  c.md = comparison_markdown(spec, c.rows);
  const std::string json = comparison_json(c.rows).dump(2) + "\n";
  const std::string html = report_html(spec, c.results, c.rows);  // all three built before any is written
  out.write("comparison.md", c.md);
  out.write("comparison.json", json);
  out.write("report.html", html);
  for (std::size_t k = 0; k < c.results.size(); ++k) {
    if (!c.rows[k].valid) {  // what it breaks and what admits a design: the summary alone, no geometry
      write_type_summary(out, c.results[k], spec);
      continue;
    }
    write_type_outputs(out, c.results[k], spec);
    if (c.rows[k].recommended) {
      c.dxf = out.dir() + "/" + c.results[k].type + "/joint.dxf";
      out.write(c.results[k].type + "/joint.dxf", dxf_text(c.results[k].geometry.joint, c.results[k].geometry.length_unit));
    }
  }
  return c;
}

int run_compare(const std::string& spec_path, const std::string& output, bool quiet, bool force) {
  using Clock = std::chrono::steady_clock;
  const Spec spec = read_spec_file(spec_path);
  const auto t0 = Clock::now();
  const std::string dir = output.empty() ? "out/" + spec.name : output;
  const WritePolicy policy{force};
  check_output_set(dir, compare_files(spec), "-o", policy);
  // Progress on a terminal (each type's stages, evaluations and best so far), quiet with -q.
  const Progress progress = progress_printer(quiet);
  for (const std::string& d : spec.defaults_used) std::fprintf(stderr, "note: %s: the default (not in the spec)\n", d.c_str());
  OutputSet out(dir, policy);  // no manifest until every file is written
  const Compared c = compare_into(spec, out, progress);
  out.finish("compare " + spec.name);
  const auto t2 = Clock::now();
  std::printf("%s\nwrote %s/comparison.md, comparison.json and report.html, and each valid type's files under %s/<type>/ (summary.json alone for the others)%s; "
              "manifest.json last (%.2f s)\n",
              c.md.c_str(), dir.c_str(), dir.c_str(), c.dxf.empty() ? "" : ("; the recommended joint's CAD profiles: " + c.dxf).c_str(),
              std::chrono::duration<double>(t2 - t0).count());
  return 0;
}

// `compare SPEC --shapes K1,K2,...`: the comparison once per contact shape, each in DIR/<shape>/,
// and DIR/shapes.{md,json}: every type's objective with every shape, and the least of them.
int run_compare_shapes(const std::string& spec_path, const std::string& output, const std::string& shapes_text,
                       const std::string& size_text, bool quiet, bool force) {
  const Spec spec = read_spec_file(spec_path);
  std::vector<std::string> problems, kinds;
  {
    std::stringstream ss(shapes_text);
    std::string k;
    while (std::getline(ss, k, ',')) {
      if (k != "circle" && k != "capsule" && k != "triangle" && k != "square" && k != "crescent" && k != "polygon")
        problems.push_back("--shapes " + shapes_text + ": \"" + k + "\" is no shape; expected circle, capsule, triangle, square, crescent or polygon");
      else if (k == "polygon" && spec.contact_shape.kind != "polygon")
        problems.push_back("--shapes " + shapes_text + ": \"polygon\" takes the spec's contact_shape polygon (its vertices and their ranges), and " +
                           spec.source + "'s contact_shape is " + spec.contact_shape.kind);
      else if (std::find(kinds.begin(), kinds.end(), k) != kinds.end())
        problems.push_back("--shapes " + shapes_text + ": \"" + k + "\" twice");
      else
        kinds.push_back(k);
    }
    if (kinds.empty() && problems.empty()) problems.push_back("--shapes: expected a list such as circle,capsule,triangle,square");
  }
  Range size = spec.contact_shape.size;
  if (!size_text.empty()) {
    double lo = 0.0, hi = 0.0;
    char colon = 0, extra = 0;
    std::stringstream ss(size_text);
    if (!(ss >> lo >> colon >> hi) || colon != ':' || (ss >> extra) || !(lo > 0.0 && lo <= hi && hi <= 1e5))
      problems.push_back("--shape-size " + size_text + ": expected MIN:MAX [mm], 0 < MIN <= MAX <= 100,000");
    else
      size = {lo, hi};
  } else if ((spec.contact_shape.kind == "circle" || spec.contact_shape.kind == "polygon") &&
             std::any_of(kinds.begin(), kinds.end(), [](const std::string& k) { return k != "circle" && k != "polygon"; })) {
    problems.push_back("--shapes: the shapes' size range is needed: --shape-size MIN:MAX [mm], or a contact_shape size in the spec");
  }
  if (!problems.empty()) throw InputError(problems);
  const std::string dir = output.empty() ? "out/" + spec.name : output;
  const WritePolicy policy{force};
  std::vector<Spec> specs;
  for (const std::string& k : kinds) {
    Spec s = spec;
    // Every contact alike: the spec's contacts' own shapes give way to the one compared.
    s.contact_shapes.clear();
    if (k != "polygon") s.contact_shape = ContactShapeSpec{k, k == "circle" ? Range{} : size, k == "circle" ? 0.0 : spec.contact_shape.angle_deg, {}};
    check_output_set(dir + "/" + k, compare_files(s), "-o", policy);  // every file checked before any work
    specs.push_back(s);
  }
  check_output_set(dir, {"shapes.md", "shapes.json"}, "-o", policy);
  const Progress progress = progress_printer(quiet);
  nlohmann::json doc = {{"spec", spec.name}, {"shapes", kinds}, {"types", spec.types}, {"rows", nlohmann::json::array()}};
  std::ostringstream md;
  md << "# Joint types and contact shapes compared for spec \"" << spec.name << "\"\n\n"
     << "Objective (what compare ranks by) in degrees, for each type with each shape; the shape's size in brackets [mm]; "
     << "sizes " << size.lo << " to " << size.hi << " mm, each shape rounded by the pin's radius (docs/joints.md).\n\n| type |";
  for (const std::string& k : kinds) md << " " << k << " |";
  md << "\n|---|";
  for (std::size_t k = 0; k < kinds.size(); ++k) md << "---|";
  md << "\n";
  std::vector<Compared> all;
  for (std::size_t k = 0; k < kinds.size(); ++k) {
    OutputSet out(dir + "/" + kinds[k], policy);
    all.push_back(compare_into(specs[k], out, progress));
    out.finish("compare " + spec.name + " --shapes (" + kinds[k] + ")");
  }
  double best = kInf;
  std::string best_words = "no valid design with any shape";
  for (std::size_t t = 0; t < spec.types.size(); ++t) {
    md << "| " << spec.types[t] << " |";
    for (std::size_t k = 0; k < kinds.size(); ++k) {
      const ComparisonRow& row = all[k].rows[t];
      const SynthResult& r = all[k].results[t];
      double shape_size = -1.0;
      for (std::size_t v = 0; v < r.design_names.size(); ++v)
        if (r.design_names[v] == "shape_size") shape_size = r.design[v];
      nlohmann::json j = {{"type", row.type}, {"shape", kinds[k]}, {"valid", row.valid}, {"outcome", row.outcome},
                          {"objective_deg", row.valid ? nlohmann::json(row.objective_deg) : nlohmann::json(nullptr)},
                          {"shape_size_mm", shape_size >= 0.0 ? nlohmann::json(shape_size) : nlohmann::json(nullptr)}};
      doc["rows"].push_back(j);
      if (!row.valid) {
        md << " " << row.outcome << " |";
        continue;
      }
      char b[64];
      std::snprintf(b, sizeof b, "%.4g", row.objective_deg);
      md << " " << b;
      if (shape_size >= 0.0) {
        std::snprintf(b, sizeof b, " (%.3g)", shape_size);
        md << b;
      }
      md << " |";
      if (row.objective_deg < best) {
        best = row.objective_deg;
        best_words = row.type + " with " + kinds[k] + " contacts";
      }
    }
    md << "\n";
  }
  doc["least"] = best_words;
  md << "\nThe least: " << best_words << ".\n";
  OutputSet top(dir, policy);
  top.write("shapes.md", md.str());
  top.write("shapes.json", doc.dump(2) + "\n");
  top.finish("compare " + spec.name + " --shapes");
  std::printf("%s\nwrote %s/shapes.md and shapes.json, and each shape's comparison under %s/<shape>/\n", md.str().c_str(), dir.c_str(), dir.c_str());
  return 0;
}
}  // namespace

void register_compare(CLI::App& app, Action& action) {
  auto spec = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  auto quiet = std::make_shared<bool>(false);
  auto force = std::make_shared<bool>(false);
  CLI::App* c = app.add_subcommand("compare", "Synthesize every requested type for a spec and compare them, with a recommendation");
  c->add_option("SPEC", *spec, "spec file (JSON)")->required();
  c->add_option("-o,--output", *out, "output directory (default out/<spec name>)");
  c->add_flag("-q,--quiet", *quiet, "no progress lines");
  auto shapes = std::make_shared<std::string>();
  auto shape_size = std::make_shared<std::string>();
  c->add_option("--shapes", *shapes, "compare contact shapes too: a list of circle, capsule, triangle, square; each shape's comparison "
                                     "in DIR/<shape>/, and DIR/shapes.{md,json} (docs/joints.md)");
  c->add_option("--shape-size", *shape_size, "the shapes' size range MIN:MAX [mm] that synthesis searches (default: the spec's contact_shape size)");
  add_force_flag(c, *force);
  c->callback([&action, spec, out, quiet, force, shapes, shape_size] {
    action = [spec, out, quiet, force, shapes, shape_size] {
      if (!shapes->empty() || !shape_size->empty()) {
        if (shapes->empty()) throw InputError({"--shape-size: given without --shapes"});
        return run_compare_shapes(*spec, *out, *shapes, *shape_size, *quiet, *force);
      }
      return run_compare(*spec, *out, *quiet, *force);
    };
  });
}

}  // namespace vj::cli
