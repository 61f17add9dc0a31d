#include "synth/search/sweep.hpp"
#include "geometry/angles.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <mutex>
#include <sstream>
#include <stdexcept>

#include "objectives/evaluate.hpp"
#include "objectives/reachable.hpp"
#include "objectives/worker_threads.hpp"
#include "synth/io/input_error.hpp"
#include "synth/io/number_text.hpp"
#include "synth/joints/registry.hpp"
#include "synth/search/synthesize.hpp"

namespace vj {

namespace {
}

SweepFactor parse_vary(const std::string& text) {
  const auto eq = text.find('=');
  SweepFactor f;
  std::vector<std::string> parts;
  if (eq != std::string::npos) {
    f.name = text.substr(0, eq);
    std::stringstream ss(text.substr(eq + 1));
    std::string item;
    while (std::getline(ss, item, ':')) parts.push_back(item);
  }
  auto bad = [&] {
    return InputError({"--vary: expected NAME=LO:HI:N with NAME one of radius, theta, ch1, ch2, LO <= HI and N a whole number >= 1, got \"" +
                       text + "\""});
  };
  if (parts.size() != 3 || (f.name != "radius" && f.name != "theta" && f.name != "ch1" && f.name != "ch2")) throw bad();
  char* end = nullptr;
  const double lo = std::strtod(parts[0].c_str(), &end);
  if (*end) throw bad();
  const double hi = std::strtod(parts[1].c_str(), &end);
  if (*end) throw bad();
  const long n = std::strtol(parts[2].c_str(), &end, 10);
  if (*end || n < 1 || !(lo <= hi) || !std::isfinite(lo) || !std::isfinite(hi)) throw bad();
  if (n > kMaxSweepValues)
    throw InputError({"--vary " + f.name + ": expected N from 1 to " + std::to_string(kMaxSweepValues) + ", got " + parts[2]});
  for (long k = 0; k < n; ++k) f.values.push_back(n == 1 ? lo : lo + k * (hi - lo) / (n - 1));
  // The values' limits are the ones Python's vary={name: values} meets, in the same words.
  if (std::vector<std::string> p = factor_problems(f, "--vary"); !p.empty()) throw InputError(p);
  return f;
}

std::vector<std::string> factor_problems(const SweepFactor& f, const std::string& field) {
  std::vector<std::string> p;
  if (f.name != "radius" && f.name != "theta" && f.name != "ch1" && f.name != "ch2") {
    p.push_back(field + ": expected a factor named radius, theta, ch1 or ch2, got \"" + f.name + "\"");
    return p;
  }
  const std::string at = field + "." + f.name;
  if (f.values.empty() || static_cast<long>(f.values.size()) > kMaxSweepValues)
    p.push_back(at + ": expected 1 to " + std::to_string(kMaxSweepValues) + " values, got " + std::to_string(f.values.size()));
  for (std::size_t i = 0; i < f.values.size(); ++i) {
    const double v = f.values[i];
    // The spec's own limits, so a sweep point is a design the spec could have asked for.
    const bool ok = f.name == "theta"    ? (v >= kMinSpecThetaDeg && v <= kMaxSpecThetaDeg)
                    : f.name == "radius" ? (v >= 0.0 && v <= kMaxSpecLength)
                                         : (v >= kMinSpecLength && v <= kMaxSpecLength);
    if (!ok) {
      char b[200];
      std::snprintf(b, sizeof b, "[%zu]: expected %s, got %g", i,
                    f.name == "theta"    ? "an angle from 1 to 89 degrees (the spec's limits)"
                    : f.name == "radius" ? "a radius from 0 to 100000 [mm] (the spec's limit)"
                                         : "a width from 0.001 to 100000 [mm] (the spec's limits)",
                    v);
      p.push_back(at + b);
    }
  }
  return p;
}

std::vector<std::string> SweepRequest::problems(FieldStyle style) const {
  std::vector<std::string> p;
  const std::string vary = field_name("vary", style);
  if (factors.empty()) p.push_back(vary + ": expected at least one factor, got none");
  for (std::size_t a = 0; a < factors.size(); ++a)
    for (std::size_t b = 0; b < a; ++b)
      if (factors[a].name == factors[b].name) p.push_back(vary + ": expected each factor once, got " + factors[a].name + " twice");
  const std::string tf = field_name("types", style);
  if (types.empty()) p.push_back(tf + ": expected at least one type, got none");
  for (std::size_t i = 0; i < types.size(); ++i) {
    if (std::find(types.begin(), types.begin() + i, types[i]) != types.begin() + i)
      p.push_back(tf + ": expected each type once, got \"" + types[i] + "\" twice");
    else if (const JointFamily* f = find_family(types[i]); !f || !f->synthesizable())
      p.push_back(tf + ": expected each one of " + synthesizable_names() + ", got \"" + types[i] + "\"");
  }
  if (shards < 1 || shard < 0 || shard >= shards)
    p.push_back(field_name("shard", style) + ": expected I/N with 0 <= I < N, got " + std::to_string(shard) + "/" + std::to_string(shards));
  if (threads < 1 || threads > kMaxSweepThreads)
    p.push_back(field_name("threads", style) + ": expected 1 to " + std::to_string(kMaxSweepThreads) + ", got " + std::to_string(threads));
  if (!p.empty()) return p;
  const long all = sweep_point_count(factors, types.size());
  if (all > kMaxSweepPoints) {
    p.push_back(vary + ": expected at most " + std::to_string(kMaxSweepPoints) + " points in all (types times every factor's N)");
  } else {
    const long mine = all / shards + (shard < all % shards ? 1 : 0);  // the indices I mod N of run_sweep
    if (mine > kMaxSweepPointsPerRun)
      p.push_back(field_name("shard", style) + ": " + std::to_string(mine) + " points in this run; expected at most " +
                  std::to_string(kMaxSweepPointsPerRun) + " a run (split the sweep in at least " +
                  std::to_string((all + kMaxSweepPointsPerRun - 1) / kMaxSweepPointsPerRun) + " shards, I/N)");
  }
  return p;
}

long sweep_point_count(const std::vector<SweepFactor>& factors, std::size_t types) {
  long n = static_cast<long>(types);
  for (const SweepFactor& f : factors) {
    const long k = static_cast<long>(f.values.size());
    if (k > 0 && n > kMaxSweepPoints / k) return kMaxSweepPoints + 1;  // stop before it overflows
    n *= k;
  }
  return n;
}

std::vector<SweepPoint> run_sweep(const Spec& spec, const std::vector<std::string>& types,
                                  const std::vector<SweepFactor>& factors, int shard, int shards, int threads,
                                  const std::function<void(long, long)>& progress, bool optimize) {
  // Enumerate: type outermost, then the factors, the first factor slowest.
  long per_type = 1;
  for (const SweepFactor& f : factors) per_type *= static_cast<long>(f.values.size());
  std::vector<SweepPoint> pts;
  for (std::size_t t = 0; t < types.size(); ++t)
    for (long k = 0; k < per_type; ++k) {
      const long index = static_cast<long>(t) * per_type + k;
      if (index % shards != shard) continue;
      SweepPoint p;
      p.index = index;
      p.type = types[t];
      long rest = k;
      p.values.resize(factors.size());
      for (std::size_t f = factors.size(); f-- > 0;) {
        p.values[f] = factors[f].values[rest % factors[f].values.size()];
        rest /= static_cast<long>(factors[f].values.size());
      }
      pts.push_back(p);
    }
  std::atomic<long> next{0}, done{0};
  std::mutex report;
  auto work = [&] {
    for (long i; (i = next++) < static_cast<long>(pts.size());) {
      SweepPoint& p = pts[i];
      JointParams q;
      q.theta = spec.theta;
      q.ch1 = 0.5 * (spec.ch1.lo + spec.ch1.hi);
      q.ch2 = 0.5 * (spec.ch2.lo + spec.ch2.hi);
      q.radius = spec.radius.lo;
      for (std::size_t f = 0; f < factors.size(); ++f) {
        const std::string& n = factors[f].name;
        if (n == "radius") q.radius = p.values[f];
        else if (n == "theta") q.theta = p.values[f] * kDegToRad;
        else if (n == "ch1") q.ch1 = p.values[f];
        else q.ch2 = p.values[f];
      }
      try {
        if (optimize) {
          Spec fixed = spec;
          fixed.theta = q.theta;
          for (std::size_t f = 0; f < factors.size(); ++f) {
            const double v = p.values[f];
            if (factors[f].name == "radius") fixed.radius = {v, v};
            else if (factors[f].name == "ch1") fixed.ch1 = {v, v};
            else if (factors[f].name == "ch2") fixed.ch2 = {v, v};
          }
          const SynthResult r = synthesize(fixed, p.type);
          p.built = r.ok;
          p.blocked = r.eval.blocked;
          p.escapes = r.measures.escapes;
          p.rotation_deg = r.eval.max_rotation / kDegToRad;
          p.reachable_upper_deg = r.measures.reachable_upper / kDegToRad;
        } else {
          const GeometryFile g = make_joint(p.type, joint_family(p.type).synthesis_variation, q);
          const Evaluation ev = evaluate_exact(g.joint);
          const RotationMeasures m = combine_measures(g.joint, ev, reachable_rotation(g.joint, ev));
          p.built = true;
          p.blocked = ev.blocked;
          p.escapes = m.escapes;
          p.rotation_deg = ev.max_rotation / kDegToRad;
          p.reachable_upper_deg = m.reachable_upper / kDegToRad;
        }
      } catch (const InputError&) {
        p.built = false;  // any other exception (a work limit) stops the run: run_on_threads rethrows it
      }
      const long d = ++done;
      if (progress) {
        std::lock_guard<std::mutex> g(report);
        progress(d, static_cast<long>(pts.size()));
      }
    }
  };
  // No more threads than points; a thread the system cannot start stops the run with an error
  // (exit 1), after the ones started have been told to stop and joined (never std::terminate).
  const long wanted = std::min<long>(std::clamp(threads, 1, kMaxSweepThreads), static_cast<long>(pts.size()));
  run_on_threads(static_cast<int>(wanted), "sweep", work, [&] { next = static_cast<long>(pts.size()); });
  return pts;
}

SweepIdentity sweep_identity(const std::string& canonical_spec, const std::vector<SweepFactor>& factors,
                             const std::vector<std::string>& types, bool optimize) {
  std::ostringstream d;
  d.precision(17);
  d << canonical_spec << "|" << (optimize ? "optimize" : "evaluate");
  for (const std::string& t : types) d << "|" << t;
  for (const SweepFactor& f : factors) {
    d << "|" << f.name;
    for (double v : f.values) d << "," << v;
  }
  std::uint64_t h = 1469598103934665603ull;  // FNV-1a 64
  for (unsigned char c : d.str()) h = (h ^ c) * 1099511628211ull;
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
  return {hex, sweep_point_count(factors, types.size())};
}

std::string sweep_csv(const std::vector<SweepFactor>& factors, const std::vector<SweepPoint>& points,
                      const SweepIdentity& identity) {
  std::ostringstream os;
  os << "index,sweep_id,sweep_points,type";
  for (const SweepFactor& f : factors) os << "," << f.name << (f.name == "theta" ? "_deg" : "");
  os << ",built,blocked,escapes,max_undesired_rotation_deg,reachable_rotation_upper_deg\n";
  char buf[64];
  for (const SweepPoint& p : points) {
    os << p.index << "," << identity.id << "," << identity.points << "," << p.type;
    for (double v : p.values) { std::snprintf(buf, sizeof buf, ",%.10g", no_negative_zero(v)); os << buf; }
    std::snprintf(buf, sizeof buf, ",%d,%d,%d,%.9g,%.9g\n", p.built, p.blocked, p.escapes, no_negative_zero(p.rotation_deg),
                  no_negative_zero(p.reachable_upper_deg));
    os << buf;
  }
  return os.str();
}

namespace {
std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> f;
  std::stringstream ss(line);
  std::string item;
  while (std::getline(ss, item, ',')) f.push_back(item);
  if (!line.empty() && line.back() == ',') f.emplace_back();
  return f;
}
bool whole_number(const std::string& s, long& v) {
  if (s.empty() || s.size() > 18) return false;
  char* end = nullptr;
  v = std::strtol(s.c_str(), &end, 10);
  return *end == 0 && v >= 0;
}
}  // namespace

std::string merge_csv(const std::vector<std::string>& texts, const std::vector<std::string>& names) {
  std::string header, id;
  std::size_t columns = 0;
  long total = -1;
  std::map<long, std::string> rows;
  for (std::size_t k = 0; k < texts.size(); ++k) {
    std::istringstream in(texts[k]);
    std::string line;
    if (!std::getline(in, line)) throw InputError({names[k] + ": empty, expected a sweep CSV"});
    if (header.empty()) {
      header = line;
      columns = split_csv_line(header).size();
      if (header.rfind("index,sweep_id,sweep_points,", 0) != 0)
        throw InputError({names[k] + ": line 1: expected a vjsynth sweep header (index,sweep_id,sweep_points,...), got \"" +
                          header.substr(0, 60) + "\""});
    } else if (line != header) {
      throw InputError({names[k] + ": header differs from " + names[0] + "'s: expected \"" + header + "\""});
    }
    for (long n = 2; std::getline(in, line); ++n) {
      if (line.empty()) continue;
      const std::string at = names[k] + ": line " + std::to_string(n) + ": ";
      const std::vector<std::string> f = split_csv_line(line);
      long index = 0, points = 0;
      if (f.size() != columns || !whole_number(f[0], index) || !whole_number(f[2], points) || f[1].size() != 16)
        throw InputError({at + "expected a row of the header's " + std::to_string(columns) + " columns (index, sweep_id, sweep_points, ...), got \"" +
                          line.substr(0, 60) + "\""});
      if (points > kMaxSweepPoints)
        throw InputError({at + "sweep_points " + f[2] + "; expected at most " + std::to_string(kMaxSweepPoints) + " (a sweep's limit)"});
      if (id.empty()) { id = f[1]; total = points; }
      if (f[1] != id || points != total)
        throw InputError({at + "a row of another sweep (sweep_id " + f[1] + ", " + f[2] + " points); expected sweep_id " + id + " of " +
                          std::to_string(total) + " points, as in the first part"});
      if (index >= total) throw InputError({at + "point " + f[0] + " out of range: expected an index below " + std::to_string(total)});
      if (!rows.emplace(index, line).second)
        throw InputError({at + "point " + std::to_string(index) + " appears in more than one part"});
    }
  }
  if (static_cast<long>(rows.size()) != total) {
    std::string missing;
    int shown = 0;
    for (long i = 0; i < total && shown < 5; ++i)
      if (!rows.count(i)) missing += (shown++ ? ", " : "") + std::to_string(i);
    throw InputError({"merge: " + std::to_string(total - static_cast<long>(rows.size())) + " of " + std::to_string(total) +
                      " points missing (first: " + missing + "); expected every shard of the sweep"});
  }
  std::string out = header + "\n";
  for (const auto& [i, row] : rows) out += row + "\n";
  return out;
}

namespace {
// A factor's axis label with its unit.
std::string axis_label(const std::string& name) { return name + (name == "theta" ? " [deg]" : " [mm]"); }
}  // namespace

std::string sweep_chart_svg(const std::vector<SweepFactor>& factors, const std::vector<SweepPoint>& points,
                            const std::string& type) {
  std::vector<const SweepPoint*> pts;
  double vmax = 0.0;
  for (const SweepPoint& p : points)
    if (p.type == type) {
      pts.push_back(&p);
      if (p.built && !p.blocked && !p.escapes) vmax = std::max(vmax, p.rotation_deg);
    }
  std::ostringstream s;
  char b[256];
  if (factors.size() == 2) {  // heat map: factor 0 across, factor 1 up
    const std::size_t nx = factors[0].values.size(), ny = factors[1].values.size();
    const double cw = 560.0 / nx, ch = 360.0 / ny;
    std::snprintf(b, sizeof b, "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"780\" height=\"470\" font-family=\"sans-serif\" font-size=\"12\">\n");
    s << b << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
    // Ticks at the cells' centres (at most about ten labels an axis), the axes' names with units.
    const std::size_t sx = std::max<std::size_t>(1, (nx + 9) / 10), sy = std::max<std::size_t>(1, (ny + 9) / 10);
    for (std::size_t i = 0; i < nx; i += sx) {
      std::snprintf(b, sizeof b, "<line x1=\"%.1f\" y1=\"380\" x2=\"%.1f\" y2=\"386\" stroke=\"#333\"/><text x=\"%.1f\" y=\"398\" text-anchor=\"middle\">%.3g</text>\n",
                    80 + (i + 0.5) * cw, 80 + (i + 0.5) * cw, 80 + (i + 0.5) * cw, factors[0].values[i]);
      s << b;
    }
    for (std::size_t i = 0; i < ny; i += sy) {
      const double y = 20 + (ny - 1 - i + 0.5) * ch;
      std::snprintf(b, sizeof b, "<line x1=\"74\" y1=\"%.1f\" x2=\"80\" y2=\"%.1f\" stroke=\"#333\"/><text x=\"70\" y=\"%.1f\" text-anchor=\"end\">%.3g</text>\n",
                    y, y, y + 4, factors[1].values[i]);
      s << b;
    }
    std::snprintf(b, sizeof b, "<text x=\"360\" y=\"416\" text-anchor=\"middle\">%s</text>\n"
                               "<text transform=\"translate(22,200) rotate(-90)\" text-anchor=\"middle\">%s</text>\n",
                  axis_label(factors[0].name).c_str(), axis_label(factors[1].name).c_str());
    s << b;
    // The colour bar: blue 0 to red vmax [deg].
    s << "<defs><linearGradient id=\"vj-rot\" x1=\"0\" y1=\"1\" x2=\"0\" y2=\"0\"><stop offset=\"0\" stop-color=\"rgb(0,60,255)\"/>"
         "<stop offset=\"1\" stop-color=\"rgb(255,60,0)\"/></linearGradient></defs>\n"
         "<rect x=\"660\" y=\"20\" width=\"18\" height=\"360\" fill=\"url(#vj-rot)\" stroke=\"#333\"/>\n";
    std::snprintf(b, sizeof b, "<text x=\"684\" y=\"24\">%.4g deg</text><text x=\"684\" y=\"200\">%.4g</text><text x=\"684\" y=\"384\">0</text>\n"
                               "<rect x=\"660\" y=\"392\" width=\"18\" height=\"12\" fill=\"#bbbbbb\"/><text x=\"684\" y=\"402\">invalid</text>\n",
                  vmax, 0.5 * vmax);
    s << b;
    for (const SweepPoint* p : pts) {
      const std::size_t ix = std::find(factors[0].values.begin(), factors[0].values.end(), p->values[0]) - factors[0].values.begin();
      const std::size_t iy = std::find(factors[1].values.begin(), factors[1].values.end(), p->values[1]) - factors[1].values.begin();
      const bool ok = p->built && !p->blocked && !p->escapes;
      const double t = ok && vmax > 0 ? p->rotation_deg / vmax : 0.0;
      std::snprintf(b, sizeof b, "<rect x=\"%.1f\" y=\"%.1f\" width=\"%.1f\" height=\"%.1f\" fill=\"%s\"><title>%s=%g %s=%g: %s</title></rect>\n",
                    80 + ix * cw, 20 + (ny - 1 - iy) * ch, cw, ch,
                    ok ? ("rgb(" + std::to_string(int(255 * t)) + ",60," + std::to_string(int(255 * (1 - t))) + ")").c_str() : "#bbbbbb",
                    factors[0].name.c_str(), p->values[0], factors[1].name.c_str(), p->values[1],
                    ok ? (std::to_string(p->rotation_deg) + " deg").c_str() : "invalid");
      s << b;
    }
    std::snprintf(b, sizeof b, "<text x=\"80\" y=\"446\">%s: max undesired rotation, blue 0 to red %.4g deg; grey: invalid (blocked, escapes or not buildable)</text>\n",
                  type.c_str(), vmax);
    s << b << "</svg>\n";
    return s.str();
  }
  // Main effects: for each factor, the mean rotation over the valid points at each value.
  const double pw = 640.0 / std::max<std::size_t>(1, factors.size());
  s << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"700\" height=\"360\" font-family=\"sans-serif\" font-size=\"12\">\n"
       "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  for (std::size_t f = 0; f < factors.size(); ++f) {
    std::vector<double> means;
    for (double v : factors[f].values) {
      double sum = 0.0;
      int n = 0;
      for (const SweepPoint* p : pts)
        if (p->values[f] == v && p->built && !p->blocked && !p->escapes) { sum += p->rotation_deg; ++n; }
      means.push_back(n ? sum / n : NAN);
    }
    std::string path;
    for (std::size_t k = 0; k < means.size(); ++k) {
      if (std::isnan(means[k])) continue;
      const double x = 40 + f * pw + (means.size() > 1 ? k * (pw - 60) / (means.size() - 1) : 0.0);
      const double y = 300 - (vmax > 0 ? means[k] / vmax : 0.0) * 260;
      std::snprintf(b, sizeof b, "%s%.1f,%.1f", path.empty() ? "M" : "L", x, y);
      path += b;
      std::snprintf(b, sizeof b, "<circle cx=\"%.1f\" cy=\"%.1f\" r=\"3\"><title>%s=%g: %.4g deg</title></circle>\n", x, y,
                    factors[f].name.c_str(), factors[f].values[k], means[k]);
      s << b;
    }
    s << "<path d=\"" << path << "\" fill=\"none\" stroke=\"#1f5fbf\" stroke-width=\"2\"/>\n";
    std::snprintf(b, sizeof b, "<text x=\"%.1f\" y=\"330\">%s (%g to %g)</text>\n", 40 + f * pw, axis_label(factors[f].name).c_str(),
                  factors[f].values.front(), factors[f].values.back());
    s << b;
  }
  for (double frac : {0.0, 0.5, 1.0}) {  // the rotation axis, shared by the panels
    std::snprintf(b, sizeof b, "<line x1=\"34\" y1=\"%.1f\" x2=\"700\" y2=\"%.1f\" stroke=\"#ddd\"/><text x=\"30\" y=\"%.1f\" text-anchor=\"end\" font-size=\"10\">%.3g</text>\n",
                  300 - frac * 260, 300 - frac * 260, 304 - frac * 260, frac * vmax);
    s << b;
  }
  std::snprintf(b, sizeof b, "<text x=\"40\" y=\"20\">%s: mean max undesired rotation [deg] per factor value (0 to %.4g deg)</text>\n", type.c_str(), vmax);
  s << b << "</svg>\n";
  return s.str();
}

}  // namespace vj
