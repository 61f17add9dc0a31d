// The comparison report's pieces (issue 5): the page is self-contained, escapes what it quotes,
// has the five figures per type it promises, and each slice drawing outlines every contact.
#include <gtest/gtest.h>

#include <regex>
#include <set>
#include <string>

#include "geometry/angles.hpp"
#include "objectives/evaluate.hpp"
#include "synth/joints/p2p2.hpp"
#include "synth/joints/registry.hpp"
#include "worlds.hpp"
#include "synth/output/motion/motion.hpp"
#include "synth/output/report/contact_strip.hpp"
#include "synth/output/report/cspace_drawing.hpp"
#include "synth/output/report/profile_chart.hpp"
#include "synth/output/report/report_html.hpp"

namespace vj {
namespace {

int count(const std::string& text, const std::string& what) {
  int n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

SynthResult a2_result(const std::string& type_name) {
  JointParams p;
  p.theta = 76.0 * kDegToRad;
  p.radius = 0.1;
  SynthResult r;
  r.type = type_name;
  r.status = "success";
  r.geometry = make_joint("P2P2", 1, p);
  r.eval = evaluate_exact(r.geometry.joint);
  r.objective = r.eval.max_rotation;
  return r;
}

// A spec for the report of A.2's family at 76 deg, by name.
Spec a2_spec(const std::string& name) {
  Spec spec;
  spec.name = name;
  spec.theta = 76.0 * kDegToRad;
  return spec;
}

TEST(Report, SelfContainedWithEightFiguresPerTypeAndEscapedText) {
  Spec spec = a2_spec("a<b>&\"c\"");
  const std::vector<SynthResult> results{a2_result("P2P2")};
  ComparisonRow row;
  row.type = "P2P2";
  row.reason = "because <x> & y";
  const std::string html = report_html(spec, results, {row});
  // drawing, animation, filmstrip, profile, contact strip, three slices
  EXPECT_EQ(count(html, "<figure class=\"vj-figure\">"), 8);
  EXPECT_EQ(count(html, "<svg "), 8);
  EXPECT_EQ(count(html, "class=\"vj-frame\""), 49);  // 48 along the path and the peak
  EXPECT_GE(count(html, "class=\"vj-holds\""), 1);    // the contact strip's active set at the peak
  EXPECT_NE(html.find("a&lt;b&gt;&amp;&quot;c&quot;"), std::string::npos);
  EXPECT_NE(html.find("because &lt;x&gt; &amp; y"), std::string::npos);
  EXPECT_EQ(html.find("<b>&"), std::string::npos);
  // No outside resource: the only URL is the SVG namespace's name.
  const std::regex outside(R"((src|href)="[a-z]+:|url\((https?:)?//|<link|@import)");
  EXPECT_FALSE(std::regex_search(html, outside));
  // Element ids are unique across the page's inline SVGs.
  std::set<std::string> ids;
  const std::regex id_attr(R"( id="([^"]+)\")");
  for (auto it = std::sregex_iterator(html.begin(), html.end(), id_attr); it != std::sregex_iterator(); ++it)
    EXPECT_TRUE(ids.insert((*it)[1]).second) << "repeated id " << (*it)[1];
}

TEST(Report, SliceOutlinesEveryContactAndMarksThePeak) {
  const SynthResult r = a2_result("P2P2");
  CSpaceDrawOptions opt;
  const std::string svg = cspace_slice_svg(r.geometry.joint, r.eval.argmax_psi, opt);
  for (const Contact& c : r.geometry.joint.contacts) EXPECT_GE(count(svg, "<title>" + c.name + " would enter"), 1) << c.name;
  const std::string chart = profile_chart_svg(r.eval, ProfileChartOptions{});
  EXPECT_EQ(count(chart, "<circle"), 1);
  char deg[32];
  std::snprintf(deg, sizeof deg, "%.4g deg", r.eval.max_rotation * kRadToDeg);
  EXPECT_NE(chart.find(deg), std::string::npos) << deg;
}

}  // namespace
}  // namespace vj

namespace vj {
namespace {
// The report's words (issue 13, item 6): statuses in words, pressures in fixed point, an escaping
// type's rotation said as such, one explanation of the slices for the page, and per-contact bound
// checks folded into one row per kind.
TEST(Report, WordsAStatusAPressureAndAnEscapeAsPeopleRead) {
  Spec spec = a2_spec("words");
  SynthResult a = a2_result("P2P2"), b = a2_result("P1P2");
  a.status = "maxeval reached";
  a.termination = Termination::budget_used;
  a.outcome = Outcome::valid;
  a.ok = true;
  for (const Contact& c : a.geometry.joint.contacts)
    a.constraints.push_back(contact_check("radius", c.name, "<= the spec's maximum [mm]", circle_radius(c.shape), "<=", 0.5));
  a.constraints.push_back(holds("every load case carried", true));
  ComparisonRow ra, rb;
  ra.type = "P2P2";
  ra.valid = true;
  ra.peak_pressure = 1164.46;
  ra.allowable_pressure = 1200.0;
  rb.type = "P1P2";
  rb.escapes = true;
  rb.rotation_deg = 45.0;
  const std::string html = report_html(spec, {a, b}, {ra, rb});
  EXPECT_NE(html.find("Status <b>budget used</b>"), std::string::npos);
  EXPECT_EQ(html.find("maxeval reached"), std::string::npos);
  EXPECT_NE(html.find("1164 of 1200"), std::string::npos);
  EXPECT_EQ(html.find("e+03"), std::string::npos);
  EXPECT_NE(html.find("escapes (&gt;= 45)"), std::string::npos);
  EXPECT_EQ(count(html, "Minkowski sum"), 1);
  EXPECT_EQ(count(html, "the spec&#39;s maximum"), 1);  // four contacts, one row
  EXPECT_NE(html.find("radius of every contact &lt;= the spec&#39;s maximum [mm] (tightest: c"), std::string::npos);
  // a condition reads yes, with no numbers beside it
  EXPECT_NE(html.find("<tr><td>every load case carried</td><td></td><td></td><td></td><td class=\"good\">yes</td></tr>"),
            std::string::npos);
}
}  // namespace
}  // namespace vj

namespace vj {
namespace {
// Slices with axes (issue 13, item 5): ticks at round values of the reference point's x and y.
TEST(Report, SliceHasAxesWithTicks) {
  const SynthResult r = a2_result("P2P2");
  const std::string svg = cspace_slice_svg(r.geometry.joint, 0.01, CSpaceDrawOptions{});
  EXPECT_NE(svg.find("text-anchor=\"middle\">0</text>"), std::string::npos);  // x = 0, the transition
  EXPECT_NE(svg.find("paint-order=\"stroke\">0</text>"), std::string::npos);  // y = 0, the first direction
  EXPECT_NE(svg.find("(axes: the reference point"), std::string::npos);
}

// Thin free regions are drawn (issue 13, item 5): A.2 has zero play, so at psi = 0 its free slice
// is the desired path itself, of zero width, which the grey leaves invisible; it is marked in cyan
// along the whole path. With play (each contact 0.05 smaller) the free region is wide enough to
// see as it is, and nothing is marked.
TEST(Report, ThinFreeRegionsAreMarkedWideOnesAreNot) {
  const Joint a2 = make_joint("P2P2", 1, a2_params()).joint;
  const std::string svg = cspace_slice_svg(a2, 0.0, CSpaceDrawOptions{});
  const auto at = svg.find("class=\"thin-free\" d=\"");
  ASSERT_NE(at, std::string::npos);
  const std::string d = svg.substr(at + 21, svg.find('"', at + 21) - at - 21);
  // one piece a column of 2 px across the whole plot: no gap along the path
  const std::regex piece("[ML]([-0-9.]+),[-0-9.]+");
  std::set<long> columns;
  for (auto it = std::sregex_iterator(d.begin(), d.end(), piece); it != std::sregex_iterator(); ++it)
    columns.insert(std::lround(std::stod((*it)[1]) * 10));
  const auto w_at = svg.find("<rect width=\"", svg.find("<defs>"));
  const double w = std::stod(svg.substr(w_at + 13));
  EXPECT_GE(columns.size(), static_cast<std::size_t>(w / 2.0) - 1) << d.substr(0, 200);
  EXPECT_NE(svg.find("free, thinner than 3 px (widened)"), std::string::npos);
  Joint play = a2;
  for (Contact& c : play.contacts) c.shape = Circle{circle_radius(c.shape) - 0.05};
  const std::string wide = cspace_slice_svg(play, 0.0, CSpaceDrawOptions{});
  EXPECT_EQ(wide.find("thin-free"), std::string::npos);
  EXPECT_EQ(wide.find("thinner than 3 px"), std::string::npos);
}
}  // namespace
}  // namespace vj

namespace vj {
namespace {
// The contact strip (issue 25): in a straight slot, a pin on each wall touches its own wall over
// the whole window, and the link turned to its closed-form limit asin(2 (h - r) / d) is held by
// both pins (each now against the other wall); a pin 2 tolerances off its wall touches none.
TEST(Report, TheContactStripShowsWhoTouchesWhatAndWhoHoldsThePeak) {
  Joint drawer = test::slot(0.5);
  drawer.contacts = {{"A", {-0.5, 0.4}, 0.1}, {"B", {0.5, -0.4}, 0.1}};
  ContactStripOptions o;
  o.title = "drawer";
  const std::string svg = contact_strip_svg(drawer, Interval{-1.0, 0.0}, o);
  EXPECT_EQ(count(svg, "class=\"vj-touch\""), 2);
  EXPECT_NE(svg.find("data-contact=\"0\" data-wall=\"0\"><title>A touches wall 0 for x in [-1, 0]"), std::string::npos) << svg;
  EXPECT_NE(svg.find("data-contact=\"1\" data-wall=\"1\"><title>B touches wall 1 for x in [-1, 0]"), std::string::npos) << svg;
  const double tol = drawn_touch_tolerance(drawer);
  Joint off = drawer;
  off.contacts[1].center.y += 2.0 * tol;
  EXPECT_EQ(touched_walls(off, Pose{-0.5, 0.0, 0.0}, tol), (std::vector<int>{0, -1}));

  const Joint two = test::two_contacts_in_slot(1.0, 0.2, 0.1);
  const Evaluation ev = evaluate_exact(two);
  EXPECT_NEAR(ev.max_rotation, std::asin(0.2), 1e-9);
  const Pose peak = slice_peak_pose(two, ev);
  EXPECT_EQ(active_set(two, peak, drawn_touch_tolerance(two)), (std::vector<bool>{true, true}));
  EXPECT_EQ(active_set(two, Pose{peak.x, peak.y, 0.0}, drawn_touch_tolerance(two)), (std::vector<bool>{false, false}));
  o.show_peak = true;
  o.peak = peak;
  const std::string held = contact_strip_svg(two, ev.window, o);
  EXPECT_EQ(count(held, "class=\"vj-holds\""), 2);
  EXPECT_NE(held.find("the link is held by left, right"), std::string::npos);
}


// A type with no valid design says where its loads fail, escaped: a designer reads the pose and
// what touches there, not only the load case's name.
TEST(Report, ATypeWithNoValidDesignSaysWhereItsLoadsFail) {
  const Spec spec = a2_spec("s");
  SynthResult r = a2_result("P1P1");
  r.ok = false;
  r.outcome = Outcome::none_found;
  r.finding = "cannot carry load case \"twist\"";
  r.loads.carried = false;
  r.loads.failure = "load case \"twist\" is not carried at x = -20.5855 (2 contacts touch; unbalanced 99.7% of the load) <&>";
  const std::string html = report_html(spec, {r}, {});
  EXPECT_NE(html.find("Its loads: load case &quot;twist&quot; is not carried at x = -20.5855 (2 contacts touch; unbalanced 99.7% of the load) &lt;&amp;&gt;."),
            std::string::npos);
  r.loads.carried = true;  // a design that carries its loads has nothing to say of them
  EXPECT_EQ(report_html(spec, {r}, {}).find("Its loads:"), std::string::npos);
}

}  // namespace
}  // namespace vj
