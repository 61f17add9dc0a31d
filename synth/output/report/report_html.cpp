#include "synth/output/report/report_html.hpp"
#include "synth/joints/registry.hpp"
#include "synth/io/text_escape.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "geometry/angles.hpp"
#include "objectives/evaluate.hpp"
#include "synth/output/report/bar_chart.hpp"
#include "synth/output/report/line_chart.hpp"
#include "synth/output/report/contact_strip.hpp"
#include "synth/output/report/cspace_drawing.hpp"
#include "synth/output/motion/motion_svg.hpp"
#include "synth/output/report/profile_chart.hpp"
#include "synth/output/status_words.hpp"
#include "synth/output/svg_drawing.hpp"

namespace vj {

namespace {

std::string esc(const std::string& in) { return markup_escape(in); }

std::string num(double v, int digits = 4) {
  char b[40];
  std::snprintf(b, sizeof b, "%.*g", digits, v);
  return b;
}

std::string fixed0(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%.0f", v);
  return b;
}

const char* kStyle = R"(
body { font-family: sans-serif; max-width: 1100px; margin: 2em auto; color: #222; line-height: 1.4; }
table { border-collapse: collapse; margin: 0.6em 0; }
th, td { border: 1px solid #bbb; padding: 3px 8px; text-align: left; font-size: 0.92em; }
th { background: #eee; }
td.bad { color: #b00; } td.good { color: #060; }
figure { display: block; margin: 0.8em 0; }
figure svg { max-width: 100%; height: auto; }
figcaption { font-size: 0.85em; color: #555; }
.slices { display: flex; flex-wrap: wrap; gap: 0 1em; }
.slices figure { flex: 1 1 45%; min-width: 300px; }
section.type { border-top: 2px solid #999; margin-top: 2em; }
.rec { background: #eef7ee; }
)";

// Runs first: collects any script error; the check at the end reads it.
const char* kErrorHook = R"(<script>window.vjErrors = []; window.addEventListener('error', function (e) { window.vjErrors.push(String(e.message || e.type)); }, true);</script>)";

const char* kCheck = R"(<script>
window.addEventListener('load', function () {
  var figs = document.querySelectorAll('figure.vj-figure');
  var shown = 0;
  figs.forEach(function (f) {
    var svg = f.querySelector('svg');
    if (!svg) return;
    var box = svg.getBBox(), rect = svg.getBoundingClientRect();
    if (box.width > 0 && box.height > 0 && rect.width > 0 && rect.height > 0 && svg.childElementCount > 1) shown++;
  });
  // Legible and whole (issue 25): the smallest text as shown [px] (its font size times the
  // figure's scale on screen), and the texts that reach outside their figure's drawing area.
  var least = Infinity, where = '', clipped = 0, clippedWhat = '';
  figs.forEach(function (f, k) {
    var svg = f.querySelector('svg');
    if (!svg || !svg.getScreenCTM()) return;
    var scale = svg.getScreenCTM().a, vb = svg.viewBox.baseVal;
    var w = vb && vb.width ? vb.width : svg.width.baseVal.value, h = vb && vb.height ? vb.height : svg.height.baseVal.value;
    svg.querySelectorAll('text').forEach(function (t) {
      var px = parseFloat(getComputedStyle(t).fontSize) * scale;
      var cap = f.querySelector('figcaption');
      if (px < least) { least = px; where = 'figure ' + (k + 1) + ' (' + (cap ? cap.textContent.slice(0, 60) : '') + '): "' + t.textContent.slice(0, 30) + '"'; }
      var m = t.getCTM(), r = t.getBBox();
      var x0 = m.a * r.x + m.c * r.y + m.e, x1 = m.a * (r.x + r.width) + m.c * (r.y + r.height) + m.e;
      var y0 = m.b * r.x + m.d * r.y + m.f, y1 = m.b * (r.x + r.width) + m.d * (r.y + r.height) + m.f;
      if (Math.min(x0, x1) < -0.5 || Math.max(x0, x1) > w + 0.5 || Math.min(y0, y1) < -0.5 || Math.max(y0, y1) > h + 0.5) {
        clipped++;
        if (!clippedWhat) clippedWhat = 'figure ' + (k + 1) + ': "' + t.textContent.slice(0, 30) + '"';
      }
    });
  });
  var b = document.body;
  b.dataset.minTextPx = isFinite(least) ? least.toFixed(1) : '0';
  b.dataset.minTextWhere = where;
  b.dataset.textsClipped = clipped;
  b.dataset.textClipped = clippedWhat;
  b.dataset.figures = figs.length;
  b.dataset.figuresShown = shown;
  b.dataset.reportStatus = window.vjErrors.length ? 'error: ' + window.vjErrors.join('; ') : (shown === figs.length ? 'ok' : 'error: a figure did not draw');
});
</script>)";

void figure(std::ostringstream& s, const std::string& svg, const std::string& caption) {
  s << "<figure class=\"vj-figure\">\n" << svg << "<figcaption>" << esc(caption) << "</figcaption>\n</figure>\n";
}

// A contact shape in words: "capsule, size 0.5 to 6 mm, turned 0 deg", "polygon of 4 vertices
// (x -1 to 1 mm, y -1 to 1 mm), turned 0 deg".
std::string shape_words(const ContactShapeSpec& c) {
  if (c.kind == "circle") return "circle";
  std::string w = c.kind;
  if (c.kind == "polygon") {
    double xlo = kInf, xhi = -kInf, ylo = kInf, yhi = -kInf;
    for (const auto& v : c.vertices) {
      xlo = std::min(xlo, v[0].lo), xhi = std::max(xhi, v[0].hi), ylo = std::min(ylo, v[1].lo), yhi = std::max(yhi, v[1].hi);
    }
    w += " of " + std::to_string(c.vertices.size()) + " vertices (x " + num(xlo) + " to " + num(xhi) + " mm, y " + num(ylo) + " to " + num(yhi) + " mm)";
  } else {
    w += ", size " + num(c.size.lo) + " to " + num(c.size.hi) + " mm";
  }
  return w + ", turned " + num(c.angle_deg) + " deg";
}

// The spec's contact shapes: every contact's, then each contact's own.
std::string shape_rows(const Spec& spec) {
  if (!spec.has_shapes()) return "";
  std::string rows = "<tr><th>contact shape</th><td>" + esc(shape_words(spec.contact_shape)) + "</td></tr>\n";
  for (const auto& [name, c] : spec.contact_shapes) rows += "<tr><th>" + esc(name) + "'s shape</th><td>" + esc(shape_words(c)) + "</td></tr>\n";
  return rows;
}

void spec_section(std::ostringstream& s, const Spec& spec) {
  s << "<h2>Spec</h2>\n<table>\n<tr><th>translation angle</th><td>" << num(spec.theta * kRadToDeg) << " deg</td></tr>\n"
    << "<tr><th>channel 1, channel 2</th><td>" << num(spec.ch1.lo) << " to " << num(spec.ch1.hi) << " mm; " << num(spec.ch2.lo) << " to "
    << num(spec.ch2.hi) << " mm</td></tr>\n"
    << "<tr><th>contact radius</th><td>" << num(spec.radius.lo) << " to " << num(spec.radius.hi) << " mm"
    << (spec.has_shapes() ? " (the rounding of each shape)" : "") << "</td></tr>\n"
    << shape_rows(spec)
    << "<tr><th>largest extent</th><td>" << num(spec.max_size) << " mm</td></tr>\n"
    << "<tr><th>plate thickness</th><td>" << num(spec.thickness) << " mm</td></tr>\n"
    << "<tr><th>pins</th><td>E " << num(spec.pin.E) << " MPa, nu " << num(spec.pin.nu) << ", pressure &le; " << num(spec.pin.allowable_pressure)
    << " MPa, shear &le; " << num(spec.pin.allowable_shear) << " MPa</td></tr>\n"
    << "<tr><th>stationary link</th><td>E " << num(spec.link.E) << " MPa, nu " << num(spec.link.nu) << ", pressure &le; "
    << num(spec.link.allowable_pressure) << " MPa</td></tr>\n";
  for (const LoadCase& l : spec.loads)
    s << "<tr><th>load \"" << esc(l.name) << "\"</th><td>force (" << num(l.force.x) << ", " << num(l.force.y) << ") N, moment " << num(l.moment)
      << " N mm, at (" << num(l.point.x) << ", " << num(l.point.y) << ") mm in the moving frame</td></tr>\n";
  s << "</table>\n";
}

void comparison_section(std::ostringstream& s, const std::vector<ComparisonRow>& rows) {
  s << "<h2>Comparison</h2>\n<table>\n<tr><th>type</th><th>valid</th><th>contacts</th><th>redundant</th><th>rotation [deg]</th>"
       "<th>slice / reachable upper [deg]</th><th>translation [mm]</th><th>peak pressure [MPa]</th><th>bounding box [mm]</th>"
       "<th>active constraints</th><th>recommended</th></tr>\n";
  for (const ComparisonRow& r : rows) {
    std::string act;
    for (const std::string& a : r.active) act += (act.empty() ? "" : "; ") + a;
    s << "<tr" << (r.recommended ? " class=\"rec\"" : "") << "><td><a href=\"#type-" << esc(r.type) << "\">" << esc(r.type) << "</a></td><td class=\""
      << (r.valid ? "good\">yes" : "bad\">no") << "</td><td>" << r.contacts << "</td><td>" << (r.redundant ? "yes" : "no") << "</td><td>"
      << esc(rotation_words(r)) << "</td><td>" << num(r.slice_deg) << " / " << num(r.reachable_upper_deg) << "</td><td>" << num(r.translation)
      << "</td><td>" << fixed0(r.peak_pressure) << " of " << fixed0(r.allowable_pressure) << "</td><td>" << num(r.size_x, 3) << " x "
      << num(r.size_y, 3) << "</td><td>" << esc(act.empty() ? "-" : act) << "</td><td>" << (r.recommended ? "<b>yes</b>" : "no") << "</td></tr>\n";
  }
  s << "</table>\n<ul>\n";
  for (const ComparisonRow& r : rows) s << "<li><b>" << esc(r.type) << "</b>: " << esc(r.reason) << "</li>\n";
  s << "</ul>\n";
  // Nominal beside as made (or as any other analysis of the spec sees it), one column per headline.
  const auto cols = analysis_columns(rows);
  if (cols.empty()) return;
  s << "<h3>Nominal and as analysed</h3>\n<table>\n<tr><th>type</th><th>slice measure, nominal [deg]</th>";
  for (const auto& c : cols)
    s << "<th>" << esc(c.second.label) << (c.second.unit.empty() ? "" : " [" + esc(c.second.unit) + "]") << "</th>";
  s << "</tr>\n";
  for (const ComparisonRow& r : rows) {
    s << "<tr><td>" << esc(r.type) << "</td><td>" << num(r.slice_deg) << "</td>";
    for (const auto& c : cols) {
      const Headline* h = find_headline(r, c.first, c.second.key);
      s << "<td>" << (h ? num(h->value) : std::string("-")) << "</td>";
    }
    s << "</tr>\n";
  }
  s << "</table>\n";
}

// The spec's analyses of this type (the joint as made, ...): their headline numbers and charts.
void as_made_section(std::ostringstream& s, const SynthResult& r) {
  for (const AnalysisReport& a : r.analyses) {
    s << "<h3>" << esc(r.type) << ": " << esc(a.analysis) << " analysis (" << esc(r.type) << "/" << esc(a.analysis) << ".json)</h3>\n<table>\n";
    for (const Headline& h : a.headlines) s << "<tr><th>" << esc(h.label) << "</th><td>" << num(h.value) << " " << esc(h.unit) << "</td></tr>\n";
    s << "</table>\n";
    for (const BarChart& c : a.charts) figure(s, bar_chart_svg(c), r.type + ", from " + r.type + "/" + a.analysis + ".json");
    for (const LineChart& c : a.line_charts) figure(s, line_chart_svg(c), r.type + ", from " + r.type + "/" + a.analysis + ".json");
  }
}

void type_section(std::ostringstream& s, const SynthResult& r) {
  s << "<section class=\"type\" id=\"type-" << esc(r.type) << "\">\n<h2>" << esc(r.type) << " (variation " << r.variation << ")</h2>\n";
  if (r.outcome == Outcome::none_exists) {  // no design was rated: the certificate and what admits one
    s << "<p>Status <b>no valid design exists</b>: " << esc(r.finding) << ".</p>\n";
    if (!r.advice.empty()) {
      s << "<p>What admits a design (any one of these):</p>\n<ul>\n";
      for (const Advice& a : r.advice) s << "<li>" << esc(a.words) << "</li>\n";
      s << "</ul>\n";
    }
    s << "</section>\n";
    return;
  }
  if (r.outcome == Outcome::none_found) {
    s << "<p class=\"finding\">No valid design found in " << r.evaluations << " evaluations. The least violating design breaks: "
      << esc(r.finding) << ".</p>\n";
    // Where its loads fail, and how: the pose and what touches there (summary.json's loads_failure).
    if (!r.loads.carried && !r.loads.failure.empty()) s << "<p>Its loads: " << esc(r.loads.failure) << ".</p>\n";
    if (r.advice.empty()) s << "<p>No change of max_size, radius.max, thickness or the allowable stresses makes it valid.</p>\n";
    else {
      s << "<p>Advice, each re-checked on the design found:</p>\n<ul>\n";
      for (const Advice& a : r.advice) s << "<li>" << esc(a.words) << ": every constraint then holds</li>\n";
      s << "</ul>\n";
    }
  }
  // A type with no valid design has its findings above; the message would list them again.
  const bool say_message = !r.message.empty() && r.outcome != Outcome::none_found;
  s << "<p>Status <b>" << esc(status_words(r)) << "</b>" << (say_message ? ": " + esc(r.message) : "") << ". " << r.evaluations
    << " evaluations in " << num(r.seconds, 3) << " s. Objective (the certified upper bound on the reachable undesired rotation): "
    << (r.nominal_violations.empty() ? num(r.nominal_objective * kRadToDeg) + " deg" : std::string("none"))
    << " for the nominal design" << (r.nominal_violations.empty() ? "" : " (it breaks a constraint)") << ", "
    << (r.ok ? num(r.objective * kRadToDeg) + " deg" : std::string("none (a constraint breaks)")) << " for the result (slice measure "
    << num(r.eval.max_rotation * kRadToDeg) << " deg, reachable rotation " << num(r.measures.reachable * kRadToDeg) << " to "
    << num(r.measures.reachable_upper * kRadToDeg) << " deg); "
    << "largest undesired translation " << num(r.eval.max_translation) << " mm.</p>\n";
  if (!r.constraints.empty()) {
    s << "<table>\n<tr><th>constraint</th><th>value</th><th></th><th>bound</th><th>holds</th></tr>\n";
    // Per-contact checks of one kind that all hold are folded into one row, showing the tightest
    // contact; a yes/no check shows yes or no; anything broken is listed on its own.
    auto row = [&](const std::string& name, const ConstraintCheck& c) {
      s << "<tr><td>" << esc(name) << "</td><td>" << (c.yes_no ? "" : num(c.value)) << "</td><td>" << (c.yes_no ? "" : esc(c.sense))
        << "</td><td>" << (c.yes_no ? "" : num(c.bound)) << "</td><td class=\"" << (c.satisfied ? "good\">yes" : "bad\">no") << "</td></tr>\n";
    };
    std::vector<std::string> folded;
    for (const ConstraintCheck& c : r.constraints) {
      if (!c.satisfied || c.group.empty()) { row(c.name, c); continue; }
      if (std::find(folded.begin(), folded.end(), c.group) != folded.end()) continue;
      bool all = true;
      const ConstraintCheck* tight = &c;
      for (const ConstraintCheck& o : r.constraints)
        if (o.group == c.group) {
          all = all && o.satisfied;
          if (std::fabs(o.value - o.bound) < std::fabs(tight->value - tight->bound)) tight = &o;
        }
      if (!all) { row(c.name, c); continue; }
      folded.push_back(c.group);
      row(c.group + " (tightest: " + tight->contact + ")", *tight);
    }
    s << "</table>\n";
  }
  const Joint& j = r.geometry.joint;
  if (j.contacts.empty()) {
    s << "<p>No geometry was built for this type, so there is nothing to draw.</p>\n</section>\n";
    return;
  }
  const std::string id = "t-" + r.type;
  DrawOptions d;
  d.title = r.type;
  d.id = id + "-drawing";
  d.width_px = 1000;
  d.unit = unit_words(r.geometry);
  const bool peaked = has_slice_peak(r.eval);
  if (peaked) d.highlight.push_back(slice_peak_pose(j, r.eval));
  // The family's own words on its stationary link, when it has any.
  const JointFamily* family = find_family(r.type);
  const std::string note = family && !family->drawing_note.empty() ? ": " + family->drawing_note : "";
  figure(s, draw_joint_svg(j, &r.eval, d),
         r.type + ": the stationary link (grey" + note + "), the moving link's contacts at poses along the desired path (dashed)" +
             (peaked ? ", and in orange the most rotated pose" : ""));
  // The motion (issue 25): the link along its path, turned as far as it can, and as a filmstrip.
  {
    const Motion m = joint_motion(j, r.eval, &r.reach);
    MotionDrawOptions md;
    md.title = r.type;
    md.unit = unit_words(r.geometry);
    md.id = id + "-motion";
    md.width_px = 720;
    figure(s, motion_animation_svg(j, m, md),
           r.type + ": the link moving along its path (it plays by itself), turned at each x as far as the slice there lets it, and "
                    "dwelling on its most rotated reachable pose");
    md.width_px = 1000;
    md.id = id + "-strip";
    figure(s, motion_filmstrip_svg(j, m, md), r.type + ": the same motion as a filmstrip, for print");
  }
  ProfileChartOptions pc;
  pc.title = r.type;
  figure(s, profile_chart_svg(r.eval, pc), r.type + ": psi_max(x), the largest undesired rotation at each point of the path (thesis figure 6.7)");
  // Under it, on the same x axis: which contact touches which wall, and what holds the peak pose.
  const RotationMeasures rm = combine_measures(j, r.eval, r.reach);
  const bool reach_peak = !rm.escapes && rm.reachable > 0.0;
  const Pose peak_pose = reach_peak ? rm.reachable_pose : (peaked ? d.highlight.front() : Pose{});
  {
    ContactStripOptions cs;
    cs.title = r.type;
    cs.x_unit = unit_words(r.geometry);
    cs.width_px = pc.width_px;
    cs.show_peak = reach_peak || peaked;
    cs.peak = peak_pose;
    figure(s, contact_strip_svg(j, r.eval.window, cs),
           r.type + ": the contact strip, where along the path each contact touches which wall, and the contacts that hold the link at "
                    "its most rotated pose");
  }
  // Slices at no rotation (the overview), then at half the peak and at the peak (signed as it is
  // reached), seen close up about the most rotated pose, where the free set pinches off. When
  // the joint does not turn, +-0.5 degrees about the transition.
  const double peak = peaked ? r.eval.argmax_psi : 0.5 * kDegToRad;
  const Pose at = peaked ? d.highlight.front() : Pose{0.0, 0.0, peak};
  const double rmax = largest_radius(j);
  const double psis[] = {0.0, 0.5 * peak, peak};
  s << "<div class=\"slices\">\n";
  for (int k = 0; k < 3; ++k) {
    CSpaceDrawOptions cs;
    cs.title = r.type;
    cs.id = id + "-cs" + std::to_string(k);
    cs.max_width_px = 520;
    cs.max_height_px = 420;
    cs.zoom = 0.5;
    if (k == 2 && (reach_peak || peaked)) {  // at the peak: its active set and reference point
      cs.holds = active_set(j, Pose{peak_pose.x, peak_pose.y, psis[k]}, drawn_touch_tolerance(j));
      cs.mark_point = true;
      cs.point = {peak_pose.x, peak_pose.y};
    }
    if (k > 0) {
      cs.focus = true;
      cs.focus_point = {at.x, at.y};
      cs.focus_half_width = 4.0 * std::max(rmax, 0.01 * (r.eval.window.hi - r.eval.window.lo));
    }
    figure(s, cspace_slice_svg(j, psis[k], cs),
           r.type + ": slice at psi = " + num(psis[k] * kRadToDeg) + " deg" + (k > 0 ? ", close up about the most rotated pose" : ""));
  }
  s << "</div>\n";
  as_made_section(s, r);
  s << "</section>\n";
}

}  // namespace

std::string report_html(const Spec& spec, const std::vector<SynthResult>& results, const std::vector<ComparisonRow>& rows) {
  std::ostringstream s;
  s << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>vjsynth: joint types compared for "
    << esc(spec.name) << "</title>\n<style>" << kStyle << "</style>\n" << kErrorHook << "\n</head>\n<body data-report-status=\"loading\">\n";
  s << "<h1>Joint types compared for spec \"" << esc(spec.name) << "\"</h1>\n"
    << "<p>Lengths in mm, forces in N, stresses in MPa, angles in degrees. Rotation is the largest of the slice measure and the "
       "reachable rotation's certified upper bound (docs/evaluator.md).</p>\n";
  spec_section(s, spec);
  comparison_section(s, rows);
  s << "<p><b>Reading the figures.</b> Each type's drawing shows the stationary link (grey) and the moving link's contacts at "
       "poses along the desired path (dashed). Its chart is psi_max(x), the largest undesired rotation at each point of the path "
       "(thesis figure 6.7). Its configuration-space slices (thesis figures 3.5 to 3.8) are taken at one rotation psi: each colour "
       "outlines where the reference point would put that contact into a wall (the walls grown by the contact's radius, CGAL's exact "
       "Minkowski sum with a " << CSpaceDrawOptions{}.disk_vertices << "-gon about the disk, shifted by -R(psi) a_i); grey is some contact in a wall, white is free, dashed is "
       "the desired path.</p>\n";
  for (const SynthResult& r : results) type_section(s, r);
  s << kCheck << "\n</body>\n</html>\n";
  return s.str();
}

}  // namespace vj
