#include "loop/data_check.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <set>
#include <sstream>

namespace liq::loop {
namespace {

using io::MeasuredSet;
using io::MeasuredTest;
using io::Quantity;

std::string num(double x) {
  std::ostringstream s;
  s.precision(3);
  s << x;
  return s.str();
}

// A number as its source wrote it: "103 cycles", "1.0", "0.94-0.97".
std::string shown(const Quantity& q) { return q.text + (q.unit == "-" ? "" : " " + q.unit); }

// "line 88" of a `file:line: key ...` location.
std::string line_of(const std::string& where) {
  const auto a = where.find(':');
  const auto b = where.find(':', a + 1);
  return a == std::string::npos || b == std::string::npos ? where : where.substr(0, b);
}

std::string name_of(const MeasuredTest& t) {
  std::string s = t.provenance;
  if (!t.label.empty()) s += " '" + t.label + "'";
  return s + " (" + t.source + ")";
}

const Quantity* outcome(const MeasuredTest& t, const std::string& k) {
  auto it = t.outcomes.find(k);
  return it == t.outcomes.end() ? nullptr : &it->second;
}
const Quantity* condition(const MeasuredTest& t, const std::string& k) {
  auto it = t.conditions.numbers.find(k);
  return it == t.conditions.numbers.end() ? nullptr : &it->second;
}

bool same(double a, double b) { return std::abs(a - b) <= 1e-9 * std::max(std::abs(a), std::abs(b)); }

// The interval a published number stands for: its range, or its value +- half its last digit.
double low(const Quantity& q) { return q.is_range() ? q.min : q.value - 0.5 * q.resolution; }
double high(const Quantity& q) { return q.is_range() ? q.max : q.value + 0.5 * q.resolution; }

// The conditions an entry states itself, and the plan row that supplies the rest.
std::string stated(const MeasuredTest& t, const std::vector<std::string>& keys) {
  std::vector<std::string> given;
  for (const std::string& k : keys)
    if (std::find(t.given.begin(), t.given.end(), k) != t.given.end()) given.push_back(k);
  io::Conditions c = t.conditions;
  std::string text;
  for (const std::string& k : given) {
    auto n = c.numbers.find(k);
    if (n != c.numbers.end()) text += (text.empty() ? "" : ", ") + k + " " + n->second.text + " " + n->second.unit;
    auto w = c.words.find(k);
    if (w != c.words.end()) text += (text.empty() ? "" : ", ") + k + " " + w->second;
  }
  if (t.plan_row > 0) text += (text.empty() ? "" : "; ") + std::string("plan row ") + std::to_string(t.plan_row) + " by this set's reading";
  return text.empty() ? "no condition stated" : text;
}

// |a - b| within the rounding of a published number b.
bool within_rounding(double a, const Quantity& b) { return std::abs(a - b.value) <= 0.5 * b.resolution * (1 + 1e-9); }

std::string conditions_text(const io::Conditions& c, const std::vector<std::string>& keys) {
  std::string s;
  for (const std::string& k : keys) {
    auto it = c.numbers.find(k);
    if (it != c.numbers.end()) s += (s.empty() ? "" : ", ") + k + " " + shown(it->second);
    auto w = c.words.find(k);
    if (w != c.words.end()) s += (s.empty() ? "" : ", ") + k + " " + w->second;
  }
  return s;
}

// Tests with one label and one source whose outcomes differ.
void same_label(const MeasuredSet& s, std::vector<Finding>& out) {
  std::map<std::string, std::vector<const MeasuredTest*>> by_label;
  for (const MeasuredTest& t : s.tests)
    if (!t.label.empty()) by_label[t.label].push_back(&t);
  for (const auto& [label, tests] : by_label) {
    std::map<std::string, std::vector<const MeasuredTest*>> by_source;
    for (const MeasuredTest* t : tests) by_source[t->source].push_back(t);
    std::string detail;
    Finding f{"same_label", "inconsistent", "", {}};
    for (const auto& [source, group] : by_source) {
      if (group.size() < 2) continue;
      for (const auto& [k, q] : group[0]->outcomes) {
        std::string values;
        bool differ = false;
        for (const MeasuredTest* t : group) {
          const Quantity* o = outcome(*t, k);
          values += (values.empty() ? "" : " vs ") + (o ? shown(*o) : std::string("none"));
          differ = differ || !o || !same(o->central(), q.central());
        }
        if (differ) detail += (detail.empty() ? "" : "; ") + source + " " + k + " " + values;
      }
      for (const MeasuredTest* t : group) f.where.push_back(line_of(t->where));
    }
    if (detail.empty()) continue;
    std::set<std::string> provenances;  // the tables, not their rows
    for (const MeasuredTest* t : tests) provenances.insert(t->provenance.substr(0, t->provenance.find(',')));
    std::string prov;
    for (const auto& p : provenances) prov += (prov.empty() ? "" : ", ") + p;
    // Could they be replicates? Two tests' ln N_L differ with sd sqrt(2) sigma_lnN.
    std::string replicate;
    for (const auto& [source, group] : by_source) {
      if (group.size() != 2) continue;
      const Quantity *a = outcome(*group[0], "N_L"), *b = outcome(*group[1], "N_L");
      if (!a || !b) continue;
      const double d = std::abs(std::log(a->central() / b->central()));
      replicate += (replicate.empty() ? "" : ", ") + source + " ln ratio " + num(d) + " = " +
                   num(d / (std::sqrt(2.0) * s.sigma_lnN.value)) + " sd";
    }
    f.message = prov + ": " + std::to_string(by_source.begin()->second.size()) + " rows share the label '" + label +
                "' with different outcomes (" + detail + "): at most one of them is that condition, unless they are "
                "replicates (" + replicate + " of a replicate difference at sigma_lnN " + num(s.sigma_lnN.value) + ")";
    out.push_back(f);
  }
}

// Cyclic tests whose stated conditions match no row of the set's plan; a lab row and its model
// row under one label are one finding.
void not_in_plan(const MeasuredSet& s, std::vector<Finding>& out) {
  if (s.plan.empty()) return;
  struct Miss {
    std::vector<const MeasuredTest*> tests;
    std::string conditions, near;
  };
  std::map<std::string, Miss> misses;
  std::vector<std::string> order;
  for (const MeasuredTest& t : s.tests) {
    if (t.test != "cyclic" || t.plan_row > 0) continue;
    // Only what a plan states is compared (not how a model held its volume, say).
    std::vector<std::string> keys;
    for (const std::string& k : t.given)
      for (const io::PlanRow& row : s.plan)
        if ((row.conditions.numbers.count(k) || row.conditions.words.count(k)) &&
            std::find(keys.begin(), keys.end(), k) == keys.end())
          keys.push_back(k);
    bool found = false;
    std::string near;
    for (const io::PlanRow& row : s.plan) {
      int mismatches = 0;
      std::string which;
      for (const std::string& k : keys) {
        auto a = t.conditions.numbers.find(k);
        auto b = row.conditions.numbers.find(k);
        if (a != t.conditions.numbers.end() && b != row.conditions.numbers.end() && !same(a->second.value, b->second.value))
          ++mismatches, which = k + " " + shown(b->second);
        auto wa = t.conditions.words.find(k);
        auto wb = row.conditions.words.find(k);
        if (wa != t.conditions.words.end() && wb != row.conditions.words.end() && wa->second != wb->second)
          ++mismatches, which = k + " " + wb->second;
      }
      if (mismatches == 0) found = true;
      if (mismatches == 1)
        near += (near.empty() ? "" : "; ") + std::string("row ") + std::to_string(row.number) + " (" +
                conditions_text(row.conditions, keys) + ")";
    }
    if (found) continue;
    const std::string key = t.provenance.substr(0, t.provenance.find(',')) + "|" + t.label;
    if (!misses.count(key)) order.push_back(key);
    Miss& m = misses[key];
    m.tests.push_back(&t);
    m.conditions = conditions_text(t.conditions, keys);
    m.near = near;
  }
  for (const std::string& key : order) {
    const Miss& m = misses.at(key);
    std::set<std::string> source_set;
    Finding f{"not_in_plan", "inconsistent", "", {}};
    for (const MeasuredTest* t : m.tests) {
      source_set.insert(t->source);
      f.where.push_back(line_of(t->where));
    }
    std::string sources;
    for (const auto& x : source_set) sources += (sources.empty() ? "" : ", ") + x;
    if (m.tests.size() > source_set.size()) sources += "; " + std::to_string(m.tests.size()) + " entries";
    const MeasuredTest& t = *m.tests[0];
    f.message = t.provenance.substr(0, t.provenance.find(',')) + (t.label.empty() ? "" : " '" + t.label + "'") + " (" + sources + "): no row of the plan has " +
                m.conditions + (m.near.empty() ? "" : "; the rows one condition away: " + m.near);
    out.push_back(f);
  }
}

// A count reported as a lab measurement in one place and as a model output in another.
void lab_and_model(const MeasuredSet& s, std::vector<Finding>& out) {
  std::map<double, std::vector<const MeasuredTest*>> by_value;
  for (const MeasuredTest& t : s.tests)
    if (const Quantity* n = outcome(t, "N_L"); n && !n->is_range()) by_value[n->value].push_back(&t);
  for (const auto& [value, tests] : by_value) {
    std::vector<const MeasuredTest*> lab, model;
    for (const MeasuredTest* t : tests) (t->source == "lab" ? lab : model).push_back(t);
    if (lab.empty() || model.empty()) continue;
    auto describe = [](const std::vector<const MeasuredTest*>& v) {
      std::string d;
      for (const MeasuredTest* t : v)
        d += (d.empty() ? "" : " and ") + t->provenance + " (" + stated(*t, {"sigma_d", "f", "waveform"}) + ")";
      return d;
    };
    Finding f{"lab_and_model", "inconsistent",
              "N_L " + num(value) + " cycles is a lab count in " + describe(lab) + " and a model count in " +
                  describe(model) + ": one source's column was copied into the other, two tests gave one count, "
                  "or the count this set reads as the model's is the lab's",
              {}};
    for (const MeasuredTest* t : tests) f.where.push_back(line_of(t->where));
    out.push_back(f);
  }
}

// One source's count at two different conditions (after the plan rows are filled in): the
// labels, or this set's reading of which plan row a count belongs to, disagree.
void same_count(const MeasuredSet& s, std::vector<Finding>& out) {
  std::map<std::pair<std::string, double>, std::vector<const MeasuredTest*>> by;
  for (const MeasuredTest& t : s.tests)
    if (const Quantity* n = outcome(t, "N_L"); n && !n->is_range()) by[{t.source, n->value}].push_back(&t);
  for (const auto& [key, tests] : by) {
    for (std::size_t a = 0; a < tests.size(); ++a)
      for (std::size_t b = a + 1; b < tests.size(); ++b) {
        std::string differs;
        for (const char* k : {"sigma_d", "f", "q_s", "sigma3c"}) {
          const Quantity *x = condition(*tests[a], k), *y = condition(*tests[b], k);
          if (x && y && !same(x->value, y->value)) differs += (differs.empty() ? "" : ", ") + std::string(k);
        }
        if (differs.empty()) continue;
        out.push_back({"same_count", "inconsistent",
                       key.first + " N_L " + num(key.second) + " cycles in " + tests[a]->provenance + " (" +
                           stated(*tests[a], {"sigma_d", "f", "waveform"}) + ") and in " + tests[b]->provenance + " (" +
                           stated(*tests[b], {"sigma_d", "f", "waveform"}) + "), which differ in " + differs +
                           ": a label, or the reading of a plan row, is wrong",
                       {line_of(tests[a]->where), line_of(tests[b]->where)}});
      }
  }
}

std::vector<const MeasuredTest*> tests_of(const MeasuredSet& s, const std::vector<std::string>& ids) {
  std::vector<const MeasuredTest*> v;
  for (const std::string& id : ids) v.push_back(s.find(id));
  return v;
}

std::string claim_name(const io::Claim& c) {
  return c.provenance + (c.text.empty() ? "" : " (\"" + c.text + "\")") +
         (c.note.empty() ? "" : " [this set's reading: " + c.note + "]");
}

void trend(const MeasuredSet& s, const io::Claim& c, std::vector<Finding>& out) {
  auto tests = tests_of(s, c.tests);
  std::vector<std::pair<double, const MeasuredTest*>> pts;
  for (const MeasuredTest* t : tests)
    if (condition(*t, c.with) && outcome(*t, c.quantity)) pts.emplace_back(condition(*t, c.with)->value, t);
  std::sort(pts.begin(), pts.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  if (pts.size() < 2) return;
  std::string xs, ys, breaks;
  bool holds = true;
  for (std::size_t k = 0; k < pts.size(); ++k) {
    xs += (k ? ", " : "") + shown(*condition(*pts[k].second, c.with));
    ys += (k ? ", " : "") + shown(*outcome(*pts[k].second, c.quantity));
    if (k == 0) continue;
    if (same(pts[k - 1].first, pts[k].first)) {  // two tests at one level: no trend between them
      breaks += std::string(breaks.empty() ? "" : ", ") + "two tests at " + shown(*condition(*pts[k].second, c.with));
      continue;
    }
    const double a = outcome(*pts[k - 1].second, c.quantity)->central(), b = outcome(*pts[k].second, c.quantity)->central();
    const bool ok = c.direction == "increasing" ? b > a : b < a;
    if (!ok) {
      holds = false;
      breaks += (breaks.empty() ? "" : ", ") + std::string(b > a ? "rises" : b < a ? "falls" : "stays") + " from " +
                shown(*condition(*pts[k - 1].second, c.with)) + " to " + shown(*condition(*pts[k].second, c.with));
    }
  }
  Finding f{"trend", holds ? "holds" : "inconsistent",
            claim_name(c) + ": " + c.quantity + " " + (c.direction == "increasing" ? "rises" : "falls") + " with " +
                c.with + "; at " + c.with + " " + xs + " it is " + ys +
                (holds ? (breaks.empty() ? "" : " (" + breaks + ")") : ": not monotone (" + breaks + ")"),
            {line_of(c.where)}};
  out.push_back(f);
}

void range(const MeasuredSet& s, const io::Claim& c, std::vector<Finding>& out) {
  auto tests = tests_of(s, c.tests);
  double lo = INFINITY, hi = -INFINITY;
  std::string outside;
  for (const MeasuredTest* t : tests) {
    const Quantity* q = outcome(*t, c.quantity);
    if (!q) continue;
    lo = std::min(lo, q->central()), hi = std::max(hi, q->central());
    // Outside only if the whole rounding interval of the value lies outside that of the claim.
    if (high(*q) < low(c.min) || low(*q) > high(c.max))
      outside += (outside.empty() ? "" : ", ") + shown(*q) + " in " + name_of(*t);
  }
  const bool exact = same(lo, c.min.value) && same(hi, c.max.value);
  Finding f{"range", outside.empty() ? (exact ? "holds" : "as rounded") : "inconsistent",
            claim_name(c) + ": " + c.quantity + " in " + shown(c.min) + "-" + shown(c.max) + "; the tests it is about give " +
                num(lo) + "-" + num(hi) + (outside.empty() ? "" : " (outside: " + outside + ")"),
            {line_of(c.where)}};
  if (f.verdict == "as rounded") f.message += ", within the rounding of the claim";
  out.push_back(f);
}

// The largest value over the tests against a published maximum.
void maximum(const MeasuredSet& s, const io::Claim& c, std::vector<Finding>& out) {
  double hi = -INFINITY;
  for (const MeasuredTest* t : tests_of(s, c.tests))
    if (const Quantity* q = outcome(*t, c.quantity)) hi = std::max(hi, q->central());
  if (!std::isfinite(hi)) return;
  const std::string verdict = same(hi, c.value.value) ? "holds" : within_rounding(hi, c.value) ? "as rounded" : "inconsistent";
  out.push_back({"max", verdict,
                 claim_name(c) + ": " + c.quantity + " reaches " + shown(c.value) + "; the tests it is about reach " + num(hi) +
                     (verdict == "as rounded" ? ", equal only within the claim's rounding" : ""),
                 {line_of(c.where)}});
}

double relative(const MeasuredTest& of, const MeasuredTest& against, const std::string& k) {
  const double a = outcome(of, k)->central(), b = outcome(against, k)->central();
  return (a - b) / b;
}

// (of - against) / against over the rounding intervals of both: [lo, hi].
std::pair<double, double> relative_bounds(const Quantity& of, const Quantity& against) {
  const double a = (low(of) - high(against)) / high(against), b = (high(of) - low(against)) / low(against);
  return {std::min(a, b), std::max(a, b)};
}

// A claimed relative difference: "holds" if the published values give it (within the claim's
// rounding), "as rounded" if only some values inside the inputs' rounding intervals do.
std::string verdict_of(double computed, std::pair<double, double> bounds, const Quantity& claim) {
  if (within_rounding(computed, claim)) return "holds";
  if (high(claim) >= bounds.first && low(claim) <= bounds.second) return "as rounded";
  return "inconsistent";
}

void relative_difference(const MeasuredSet& s, const io::Claim& c, std::vector<Finding>& out) {
  const MeasuredTest* of = s.find(c.of);
  const MeasuredTest* against = s.find(c.against);
  const Quantity *a = outcome(*of, c.quantity), *b = outcome(*against, c.quantity);
  if (!a || !b) return;
  double r = relative(*of, *against, c.quantity);
  auto bounds = relative_bounds(*a, *b);
  if (c.absolute) {
    r = std::abs(r);
    bounds = {bounds.first <= 0 && bounds.second >= 0 ? 0 : std::min(std::abs(bounds.first), std::abs(bounds.second)),
              std::max(std::abs(bounds.first), std::abs(bounds.second))};
  }
  const std::string verdict = verdict_of(r, bounds, c.value);
  out.push_back({"relative_difference", verdict,
                 claim_name(c) + ": " + c.quantity + " of " + name_of(*of) + " against " + name_of(*against) +
                     " differs by " + shown(c.value) + "; the two values (" + shown(*a) + ", " + shown(*b) + ") give " +
                     num(100 * r) + " % (" + num(100 * bounds.first) + " to " + num(100 * bounds.second) +
                     " % within their rounding)",
                 {line_of(c.where)}});
}

void mean_relative_difference(const MeasuredSet& s, const io::Claim& c, std::vector<Finding>& out) {
  double sum = 0, lo = 0, hi = 0;
  std::string each;
  for (const auto& [a, b] : c.pairs) {
    const double r = relative(*s.find(a), *s.find(b), c.quantity);
    const auto bounds = relative_bounds(*outcome(*s.find(a), c.quantity), *outcome(*s.find(b), c.quantity));
    sum += r, lo += bounds.first, hi += bounds.second;
    each += (each.empty() ? "" : ", ") + num(100 * r) + " %";
  }
  const double n = double(c.pairs.size());
  double mean = sum / n;
  std::pair<double, double> bounds{lo / n, hi / n};
  if (c.absolute) {
    mean = std::abs(mean);
    bounds = {bounds.first <= 0 && bounds.second >= 0 ? 0 : std::min(std::abs(bounds.first), std::abs(bounds.second)),
              std::max(std::abs(bounds.first), std::abs(bounds.second))};
  }
  out.push_back({"mean_relative_difference", verdict_of(mean, bounds, c.value),
                 claim_name(c) + ": " + c.quantity + " differs by " + shown(c.value) + " on average; its " +
                     std::to_string(c.pairs.size()) + " pairs differ by " + each + ", mean " + num(100 * mean) + " % (" +
                     num(100 * bounds.first) + " to " + num(100 * bounds.second) + " % within their rounding)",
                 {line_of(c.where)}});
}

void studied_range(const MeasuredSet& s, const io::Claim& c, std::vector<Finding>& out) {
  double lo = INFINITY, hi = -INFINITY;
  for (const MeasuredTest& t : s.tests)
    if (const Quantity* q = condition(t, c.condition)) lo = std::min(lo, q->value), hi = std::max(hi, q->value);
  for (const io::PlanRow& r : s.plan)
    if (auto it = r.conditions.numbers.find(c.condition); it != r.conditions.numbers.end())
      lo = std::min(lo, it->second.value), hi = std::max(hi, it->second.value);
  const bool ok = std::isfinite(lo) && same(lo, c.min.value) && same(hi, c.max.value);
  const double f = c.min.written / c.min.value;  // back to the claim's unit
  out.push_back({"studied_range", ok ? "holds" : "inconsistent",
                 claim_name(c) + ": " + c.condition + " " + shown(c.min) + "-" + shown(c.max) + " studied; the set's tests and plan use " +
                     (std::isfinite(lo) ? num(lo * f) + "-" + num(hi * f) + " " + c.min.unit : std::string("none")),
                 {line_of(c.where)}});
}

// Zm >= Z whenever Z >= 1. With C contacts among N particles, N1 of them with one contact and
// N0 with none: Z = 2C/N, Zm = (2C - N1)/(N - N1 - N0), and Zm >= Z <=> 2C (N1 + N0) >= N N1
// <=> Z (N1 + N0) >= N1, true when Z >= 1 (Thornton's definition, the paper's Eqs. 8-9).
void order(const MeasuredSet& s, const io::Claim& c, std::set<std::string>& seen, std::vector<Finding>& out) {
  for (const io::Claim& o : s.claims)
    if (&o != &c && o.kind == "order" && o.greater == c.lesser && o.lesser == c.greater && &o > &c)
      out.push_back({"order", "inconsistent",
                     claim_name(c) + " says " + c.greater + " > " + c.lesser + "; " + claim_name(o) + " says " + o.greater +
                         " > " + o.lesser,
                     {line_of(c.where), line_of(o.where)}});
  for (const MeasuredTest& t : s.tests) {
    if (!c.tests.empty() && std::find(c.tests.begin(), c.tests.end(), t.id) == c.tests.end()) continue;
    const Quantity* g = outcome(t, c.greater);
    const Quantity* l = outcome(t, c.lesser);
    if (!g || !l) continue;
    // One finding per entry and pair of measures, whichever claim reaches it first.
    const std::string key = t.id + "|" + std::min(c.greater, c.lesser) + "|" + std::max(c.greater, c.lesser);
    if (!seen.insert(key).second) continue;
    const bool holds = g->central() > l->central();
    const Quantity* Z = c.greater == "Z" ? g : c.lesser == "Z" ? l : nullptr;
    const Quantity* Zm = c.greater == "Zm" ? g : c.lesser == "Zm" ? l : nullptr;
    std::string why;
    if (Z && Zm && Z->central() > Zm->central() && Z->central() >= 1)
      why = "; Z > Zm is impossible at Z >= 1 (Zm - Z has the sign of Z (N1 + N0) - N1 >= 0)";
    const bool ok = holds && why.empty();
    out.push_back({"order", ok ? "holds" : "inconsistent",
                   claim_name(c) + ": " + c.greater + " > " + c.lesser + "; " + name_of(t) + " gives " + c.greater + " " +
                       shown(*g) + ", " + c.lesser + " " + shown(*l) + why,
                   {line_of(c.where), line_of(t.where)}});
  }
}

// A porosity said to change in tests whose volume is held constant: the specimen's porosity is
// fixed there, so only a local measure (measurement spheres) can move, and then the rest of
// the specimen must move the other way.
void porosity_trend(const MeasuredSet& s, const io::Claim& c, std::vector<Finding>& out) {
  std::string fixed;
  std::vector<std::string> where = {line_of(c.where)};
  for (const MeasuredTest* t : tests_of(s, c.tests)) {
    auto v = t->conditions.words.find("volume");
    if (v != t->conditions.words.end() && v->second == "constant") {
      fixed += (fixed.empty() ? "" : ", ") + t->id;
      where.push_back(line_of(t->where));
    }
  }
  if (fixed.empty()) return;
  out.push_back({"porosity_trend", "inconsistent",
                 claim_name(c) + ": porosity " + (c.direction == "increasing" ? "rises" : "falls") +
                     " during cyclic loading, in tests run at constant volume (" + fixed +
                     "), whose porosity cannot change; only a local measure can, with the rest of the specimen "
                     "moving the other way",
                 where});
}

void claims(const MeasuredSet& s, std::vector<Finding>& out) {
  std::set<std::string> seen;
  for (const io::Claim& c : s.claims) {
    if (c.kind == "trend") trend(s, c, out);
    if (c.kind == "range") range(s, c, out);
    if (c.kind == "max") maximum(s, c, out);
    if (c.kind == "relative_difference") relative_difference(s, c, out);
    if (c.kind == "mean_relative_difference") mean_relative_difference(s, c, out);
    if (c.kind == "studied_range") studied_range(s, c, out);
    if (c.kind == "order") order(s, c, seen, out);
    if (c.kind == "porosity_trend") porosity_trend(s, c, out);
  }
}

// ru = du/sigma'_3c above 1 is a negative effective confining stress.
void ru_above_one(const MeasuredSet& s, std::vector<Finding>& out) {
  for (const MeasuredTest& t : s.tests)
    if (const Quantity* ru = outcome(t, "ru_peak"); ru && low(*ru) > 1)
      out.push_back({"ru_above_one", "implausible",
                     name_of(t) + ": peak ru " + shown(*ru) +
                         " > 1 would be a negative effective confining stress: a measuring error of the order of " +
                         num((ru->central() - 1) * 100) +
                         " % of sigma'_3c (transducer accuracy or drift, pore pressure not equalised at the "
                         "specimen's end, membrane restraint), which the source does not discuss",
                     {line_of(ru->where)}});
}

void criterion_missing(const MeasuredSet& s, std::vector<Finding>& out) {
  for (const std::string source : {"lab", "model"}) {
    std::vector<std::string> where;
    std::string names;
    for (const MeasuredTest& t : s.tests)
      if (const Quantity* n = outcome(t, "N_L"); n && t.source == source && n->criterion.empty()) {
        where.push_back(line_of(n->where));
        names += (names.empty() ? "" : ", ") + t.id;
      }
    if (!where.empty())
      out.push_back({"criterion_missing", "not stated",
                     "the " + source + " N_L criterion (ru >= 0.95? 5% double-amplitude strain? the flow point?) is not "
                     "stated for " + std::to_string(where.size()) + " counts (" + names +
                     "): a model can be compared with them only under an assumed criterion",
                     where});
  }
}

// A lab peak ru under a one-way wave against what its stress ratio allows.
void one_way_ru(const MeasuredSet& s, std::vector<Finding>& out) {
  auto bound = s.assumptions.find("phi_cs_max");
  if (bound == s.assumptions.end()) return;
  const double phi = bound->second.value;
  for (const MeasuredTest& t : s.tests) {
    const Quantity *ru = outcome(t, "ru_peak"), *qs = condition(t, "q_s"), *sd = condition(t, "sigma_d"),
                   *s3 = condition(t, "sigma3c");
    if (t.test != "cyclic" || !ru || !qs || !sd || !s3) continue;
    const double q_min = qs->value - sd->value;
    if (!(q_min > 0)) continue;  // a two-way wave passes q = 0, where ru 1 is reachable
    const double ru_max = max_ru_one_way(q_min, s3->value, phi);
    if (low(*ru) <= ru_max) continue;  // within the rounding of the published ru
    // The stress ratio M the measured ru needs at q_min: 1/M = (1 - ru) sigma3c / q_min + 1/3.
    const double inv_M = (1 - ru->central()) * s3->value / q_min + 1.0 / 3.0;
    std::string needs;
    if (inv_M <= 1.0 / 3.0) {
      needs = "more than any friction angle gives (M <= 3)";
    } else {
      const double M = 1 / inv_M;
      const double sin_phi = 3 * M / (6 + M);
      needs = "M " + num(M) + " (phi' " + num(std::asin(sin_phi) * 180 / std::numbers::pi) + " deg)";
    }
    out.push_back({"one_way_ru", "implausible",
                   name_of(t) + ": peak ru " + shown(*ru) + " under a one-way wave (q >= q_s - sigma_d = " + num(q_min / 1e3) +
                       " kPa, q_s from " + qs->provenance + ", at sigma'_3c " + num(s3->value / 1e3) +
                       " kPa) needs q/p' up to " + needs + "; with phi'_cs <= " + shown(bound->second) +
                       " the specimen reaches ru " + num(ru_max) + " at most (exceeded by " +
                       num(ru->central() - ru_max) + ") while the load is delivered as programmed: the delivered q "
                       "fell below q_s - sigma_d as the specimen failed, or the pore pressure is mismeasured",
                   {line_of(ru->where)}});
  }
}

// A model's contact stiffness against the skeleton modulus it is said to give.
void stiffness_scale(const MeasuredSet& s, std::vector<Finding>& out) {
  const io::ModelParameter *kn = nullptr, *ks = nullptr;
  for (const auto& p : s.parameters) {
    if (p.name == "kn" && !kn) kn = &p;
    if (p.name == "ks" && !ks) ks = &p;
  }
  const Quantity *E = nullptr, *Z = nullptr, *n = nullptr, *D = nullptr;
  const MeasuredTest* Et = nullptr;
  for (const MeasuredTest& t : s.tests) {
    if (t.source != "model") continue;
    if (!E && t.test == "monotonic_cu" && outcome(t, "initial_modulus")) E = outcome(t, "initial_modulus"), Et = &t;
    if (!Z && outcome(t, "Z")) Z = outcome(t, "Z");
    if (!n && outcome(t, "porosity")) n = outcome(t, "porosity");
  }
  for (const MeasuredTest& t : s.tests)
    if (!D && condition(t, "diameter")) D = condition(t, "diameter");
  if (!kn || !E || !Z || !n || !D) return;
  const double k_s = ks ? ks->quantity.value : kn->quantity.value;
  const double phi = 1 - n->central();
  // A CU test's initial modulus is undrained (constant volume): E_u = 3 G.
  const auto d = Et->conditions.words.find("drainage");
  const bool undrained = d != Et->conditions.words.end() && d->second == "undrained";
  const double R = affine_radius_for_modulus(kn->quantity.value, k_s, Z->central(), phi, E->value, undrained);
  out.push_back({"stiffness_scale", R / 10 > D->value / 2 ? "inconsistent" : "holds",
                 kn->quantity.provenance + ": kn " + shown(kn->quantity) + " gives the " +
                     (undrained ? "undrained " : "") + "initial modulus " + shown(*E) + " of " + name_of(*Et) +
                     " with particles of radius at most " + num(R) + " m (the affine estimate, the stiffest, at Z " +
                     num(Z->central()) + " and solid fraction " + num(phi) + "; " + num(R / 10) +
                     " m if the packing is 10x softer), against a specimen " + shown(*D) +
                     " across; unless the number is a modulus in Pa (PFC's emod), not a stiffness in N/m",
                 {line_of(kn->quantity.where), line_of(E->where)}});
}

// The same model parameter published twice with different values.
void parameter_conflict(const MeasuredSet& s, std::vector<Finding>& out) {
  std::map<std::string, std::vector<const io::ModelParameter*>> by_name;
  for (const auto& p : s.parameters) by_name[p.name].push_back(&p);
  for (const auto& [name, ps] : by_name) {
    std::string values;
    bool differ = false;
    Finding f{"parameter_conflict", "", "", {}};
    for (const auto* p : ps) {
      values += (values.empty() ? "" : " and ") + shown(p->quantity) + " (" + p->quantity.provenance + ")";
      differ = differ || !same(p->quantity.value, ps[0]->quantity.value);
      f.where.push_back(line_of(p->quantity.where));
    }
    if (ps.size() < 2) continue;
    f.verdict = differ ? "inconsistent" : "holds";
    f.message = name + ": " + values;
    out.push_back(f);
  }
}

}  // namespace

double affine_radius_for_modulus(double kn, double ks, double Z, double phi, double E, bool undrained) {
  // K R = Z phi kn / (6 pi), G R = Z phi (2 kn + 3 ks) / (20 pi), nu = (kn - ks) / (4 kn + ks).
  if (undrained) return 3 * Z * phi * (2 * kn + 3 * ks) / (20 * std::numbers::pi * E);  // E_u = 3 G
  const double nu = (kn - ks) / (4 * kn + ks);
  return Z * phi * kn * (1 - 2 * nu) / (2 * std::numbers::pi * E);  // E = 3 K (1 - 2 nu)
}

double max_ru_one_way(double q_min, double sigma3c, double phi_deg) {
  const double sp = std::sin(phi_deg * std::numbers::pi / 180);
  const double M = 6 * sp / (3 - sp);
  return 1 - q_min * (1 / M - 1.0 / 3.0) / sigma3c;
}

std::vector<Finding> check_measured_set(const io::MeasuredSet& s) {
  std::vector<Finding> out;
  same_label(s, out);
  not_in_plan(s, out);
  lab_and_model(s, out);
  same_count(s, out);
  claims(s, out);
  ru_above_one(s, out);
  criterion_missing(s, out);
  one_way_ru(s, out);
  stiffness_scale(s, out);
  parameter_conflict(s, out);
  return out;
}

}  // namespace liq::loop
