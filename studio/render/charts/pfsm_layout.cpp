#include "studio/render/charts/pfsm_layout.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "studio/render/charts/pfsm_diagram.hpp"
#include "studio/render/charts/vec_math.hpp"
#include "studio/render/text_fit.hpp"

namespace sms::render {

namespace {

using control::Condition;

using namespace vec_math;

ImVec2 text_size(ImFont* font, const std::string& text) { return font->CalcTextSizeA(font->FontSize, 1e9f, 0, text.c_str()); }

// A label's box: its text with a little room around it.
LayoutBox box_around(ImVec2 centre, ImVec2 size) { return {centre - size * 0.5f - ImVec2(3, 1), centre + size * 0.5f + ImVec2(3, 1)}; }

std::string condition_code(Condition c) {
  switch (c) {
    case Condition::BlackFloor: return "B";
    case Condition::GreyFloor: return "G";
    case Condition::WhiteFloor: return "W";
    case Condition::NeighbourCount: return "N";
    case Condition::InvertedNeighbourCount: return "IN";
    case Condition::FixedProbability: return "P";
  }
  return "?";
}

std::string one_decimal(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f", v);
  return text;
}

double most_firings_per_run(const control::PfsmDescription& pfsm, const control::PfsmUsage& usage) {
  double most = 0;
  for (std::size_t s = 0; s < pfsm.states.size() && s < usage.firings.size(); ++s)
    for (std::size_t k = 0; k < pfsm.states[s].transitions.size() && k < usage.firings[s].size(); ++k)
      most = std::max(most, usage.firings_per_run(static_cast<int>(s), static_cast<int>(k)));
  return most;
}

// Labels go beside their diamond where they cover no diamond, state, header or label placed
// before; a little further off (joined by a leader) when nothing touching is free.
class LabelPlacer {
 public:
  LabelPlacer(ImVec2 lo, ImVec2 hi) : lo_(lo), hi_(hi) {}
  void block(const LayoutBox& box) { taken_.push_back(box); }
  bool free(const LayoutBox& box) const {
    return box.inside(lo_, hi_) && std::none_of(taken_.begin(), taken_.end(), [&](const LayoutBox& t) { return t.overlaps(box); });
  }
  // The centre of a label of `size` by a diamond of half-diagonal `diamond` at `at`, preferring
  // the side `side` points to; `far` is set when it stands off. False: nowhere is free.
  bool place(ImVec2 at, float diamond, ImVec2 side, ImVec2 size, ImVec2& centre, bool& far) {
    const float gap = 5;
    const auto beside = [&](ImVec2 d, float extra) { return at + d * (diamond + gap + extra) + ImVec2(d.x * size.x / 2, d.y * size.y / 2); };
    const ImVec2 touching[] = {beside(side, 0), beside({1, 0}, 0), beside({-1, 0}, 0), beside(side * -1.0f, 0), beside({0, -1}, 0), beside({0, 1}, 0)};
    for (const ImVec2& c : touching)
      if (try_take(c, size, centre)) return far = false, true;
    for (const float extra : {8.0f, 18.0f, 30.0f, 44.0f})
      for (int k = 0; k < 16; ++k) {
        const float a = 6.2831853f * static_cast<float>(k) / 16.0f;
        if (try_take(beside(ImVec2(std::cos(a), std::sin(a)), extra), size, centre)) return far = true, true;
      }
    return false;
  }

 private:
  bool try_take(ImVec2 c, ImVec2 size, ImVec2& centre) {
    const LayoutBox box = box_around(c, size);
    if (!free(box)) return false;
    taken_.push_back(box);
    centre = c;
    return true;
  }
  ImVec2 lo_, hi_;
  std::vector<LayoutBox> taken_;
};

struct Area {
  float x0, y0, x1, y1;
};

// The behaviour's name inside its circle: in the body font, else the small one, else broken
// after its hyphen ("anti-" over "phototaxis"); the circle grows for what still would not fit.
void name_in_circle(StateLayout& s, const std::string& name, const Fonts& f) {
  const float room = 2 * s.radius - 8;
  s.name = {name};
  s.name_font = text_size(f.body, name).x <= room ? f.body : f.small;
  if (text_size(s.name_font, name).x <= room) return;
  if (const auto hyphen = name.find('-'); hyphen != std::string::npos) s.name = {name.substr(0, hyphen + 1), name.substr(hyphen + 1)};
  float widest = 0;
  for (const std::string& line : s.name) widest = std::max(widest, text_size(f.small, line).x);
  s.radius = std::max(s.radius, widest / 2 + 5);
}

// The states on an ellipse filling the area (the first at the left, clockwise), each circle
// large enough for its name.
void place_states(PfsmLayout& l, const Fonts& f, const control::PfsmDescription& pfsm, const control::PfsmUsage* usage,
                  const std::vector<int>& numbers, const Area& a) {
  const std::size_t n = pfsm.states.size();
  const float aw = a.x1 - a.x0, ah = a.y1 - a.y0, header = f.small->FontSize + 6;
  const float r = std::clamp(std::min(aw, ah) * 0.1f, 22.0f, 70.0f);
  // The states on a circle, stretched to fill the area: room for a header above the top
  // state and below the bottom one, and for labels beside the outer ones.
  const ImVec2 centre((a.x0 + a.x1) / 2, (a.y0 + a.y1) / 2);
  std::vector<ImVec2> unit_at;
  for (std::size_t k = 0; k < n; ++k) {
    const float angle = 3.14159265f * (1.0f + 2.0f * static_cast<float>(k) / static_cast<float>(n));
    unit_at.push_back(n == 1 ? ImVec2(0, 0) : ImVec2(std::cos(angle), -std::sin(angle)));
  }
  ImVec2 lo(1e9f, 1e9f), hi(-1e9f, -1e9f);
  for (const ImVec2& u : unit_at) lo = ImVec2(std::min(lo.x, u.x), std::min(lo.y, u.y)), hi = ImVec2(std::max(hi.x, u.x), std::max(hi.y, u.y));
  const float half_w = std::max(r * 1.4f, aw / 2 - r - std::max(aw * 0.13f, 36.0f));
  const float half_h = std::max(r * 1.2f, ah / 2 - r - header - 6);
  const auto stretch = [](float v, float from_lo, float from_hi, float half) {
    return from_hi - from_lo < 1e-3f ? 0.0f : (2 * (v - from_lo) / (from_hi - from_lo) - 1) * half;
  };
  l.states.clear();
  for (std::size_t k = 0; k < n; ++k) {
    StateLayout s;
    // Two states sit a little closer than the full width, so their arrows stay short.
    const float squeeze = n == 2 ? 0.8f : 1.0f;
    s.centre = centre + ImVec2(stretch(unit_at[k].x, lo.x, hi.x, half_w * squeeze), stretch(unit_at[k].y, lo.y, hi.y, half_h));
    s.radius = r;
    s.number = k < numbers.size() ? numbers[k] : static_cast<int>(k);
    s.parameter = behaviour_parameter(pfsm.states[k]);
    name_in_circle(s, behaviour_name(pfsm.states[k].behaviour), f);
    s.header = "S" + std::to_string(s.number) + (usage ? ": " + one_decimal(100 * usage->share(static_cast<int>(k))) + "% of robot-ticks" : "");
    const ImVec2 size = text_size(f.small, s.header);
    // Above the circle, or below it for a state in the lower half, where the arrows come in from above.
    const float above = s.centre.y > centre.y + 1 ? -1.0f : 1.0f;
    s.header_box = box_around(s.centre - ImVec2(0, above * (s.radius + 4 + size.y / 2)), size);
    // Kept inside the picture (with room for its colour dot) when the state is near an edge.
    const float shift = std::max(0.0f, a.x0 + 12 - s.header_box.min.x) - std::max(0.0f, s.header_box.max.x - a.x1);
    s.header_box.min.x += shift, s.header_box.max.x += shift;
    l.states.push_back(s);
  }
}

// Transitions between the same two states spread sideways, each direction bending to its own
// right, so A->B and B->A never overlap.
void place_transitions(PfsmLayout& l, const control::PfsmDescription& pfsm, const control::PfsmUsage* usage) {
  const std::size_t n = pfsm.states.size();
  const float r = l.states.empty() ? 0 : l.states[0].radius;
  l.diamond = std::clamp(r * 0.42f, 11.0f, 22.0f);
  const double most = usage ? most_firings_per_run(pfsm, *usage) : 0;
  std::map<std::pair<std::size_t, std::size_t>, int> drawn;
  l.transitions.clear();
  for (std::size_t i = 0; i < n; ++i) {
    const auto& transitions = pfsm.states[i].transitions;
    for (std::size_t ti = 0; ti < transitions.size(); ++ti) {
      const control::TransitionDescription& t = transitions[ti];
      const auto d = static_cast<std::size_t>(control::destination_state(static_cast<int>(i), t.destination_index));
      if (d >= n) continue;
      TransitionLayout tl;
      tl.from = i, tl.to = d, tl.index = ti;
      const ImVec2 a = l.states[i].centre, b = l.states[d].centre;
      const ImVec2 dir = unit(b - a), side(dir.y, -dir.x);
      const int k = drawn[{i, d}]++;
      // A little before the middle, so the diamonds of crossing diagonals do not meet.
      tl.diamond = a + (b - a) * 0.42f + side * (l.diamond * 1.2f + static_cast<float>(k) * l.diamond * 2.6f);
      tl.start = a + unit(tl.diamond - a) * l.states[i].radius;
      tl.end = b + unit(tl.diamond - b) * l.states[d].radius;
      const double fired = usage ? usage->firings_per_run(static_cast<int>(i), static_cast<int>(ti)) : 0;
      tl.width = usage ? 1.0f + (most > 0 ? 7.0f * static_cast<float>(fired / most) : 0.0f) : 2.0f;
      tl.code = condition_code(t.condition);
      tl.label = condition_parameters(t) + (usage ? ", " + one_decimal(fired) + " per run" : "");
      l.transitions.push_back(tl);
    }
  }
}

// Every label beside its diamond, or a note.
void place_labels(PfsmLayout& l, const Fonts& f, const Area& a) {
  LabelPlacer placer(ImVec2(a.x0, a.y0), ImVec2(a.x1, a.y1));
  const float dm = l.diamond;
  for (const TransitionLayout& t : l.transitions) placer.block({t.diamond - ImVec2(dm, dm), t.diamond + ImVec2(dm, dm)});
  for (const StateLayout& s : l.states) {
    placer.block({s.centre - ImVec2(s.radius, s.radius), s.centre + ImVec2(s.radius, s.radius)});
    placer.block(s.header_box);
  }
  if (!l.states.empty()) {  // the entry arrow into the first state
    const ImVec2 c = l.states[0].centre;
    placer.block({c - ImVec2(l.states[0].radius + 40, 6), c + ImVec2(-l.states[0].radius, 6)});
  }
  int notes = 0;
  for (TransitionLayout& t : l.transitions) {
    const ImVec2 dir = unit(l.states[t.to].centre - l.states[t.from].centre);
    const ImVec2 size = text_size(f.small, t.label);
    if (placer.place(t.diamond, dm, ImVec2(dir.y, -dir.x), size, t.label_centre, t.leader)) {
      t.label_box = box_around(t.label_centre, size);
      continue;
    }
    // No free place: a number beside the diamond, the label under the picture.
    t.note = ++notes;
    const ImVec2 marker = text_size(f.small, std::to_string(t.note));
    bool unused = false;
    if (!placer.place(t.diamond, dm, ImVec2(dir.y, -dir.x), marker, t.label_centre, unused))
      t.label_centre = t.diamond + ImVec2(dm + 2 + marker.x / 2, -dm);
    t.leader = false;
    t.label_box = box_around(t.label_centre, marker);
  }
}

// "1: p 0.87, 5.9 per run   2: ...": the labels that went under the picture.
std::string notes_of(const PfsmLayout& l) {
  std::string notes;
  for (const TransitionLayout& t : l.transitions)
    if (t.note > 0) notes += (notes.empty() ? "" : "   ") + std::to_string(t.note) + ": " + t.label;
  return notes;
}

std::vector<std::string> footer_lines(const std::string& notes, const Fonts& f, const control::PfsmUsage* usage, float width) {
  std::vector<std::string> lines;
  if (!notes.empty())
    for (const std::string& line : wrap_text(f.small, notes, width, 4)) lines.push_back(line);
  if (usage) {
    const std::string how = "fill: the state's share of the robot-ticks · line width: the transition's firings per run, summed over the swarm (" +
                            std::to_string(usage->runs) + " runs) · colours: the states' in a playback";
    for (const std::string& line : wrap_text(f.small, how, width, 3)) lines.push_back(line);
  }
  const std::string key = "B black floor · G gray floor · W white floor · N neighbour count · IN inverted neighbour count · P fixed probability";
  for (const std::string& line : wrap_text(f.small, key, width, 3)) lines.push_back(line);
  return lines;
}

}  // namespace

PfsmLayout layout_pfsm(const Fonts& f, float width, float height, const control::PfsmDescription& pfsm, const std::string& title,
                       const control::PfsmUsage* usage, const std::vector<int>& state_numbers) {
  PfsmLayout l;
  l.width = width, l.height = height;
  l.title_lines = wrap_text(f.title, title, width - 24, 2);
  const float top = l.title_top + static_cast<float>(l.title_lines.size()) * f.title->FontSize + 8;
  const float line = f.small->FontSize + 2;
  // Notes take room from the drawing, which may leave fewer labels room: a few passes settle it.
  std::string reserved;
  for (int pass = 0; pass < 6; ++pass) {
    const float footer_height = static_cast<float>(footer_lines(reserved, f, usage, width - 24).size()) * line + 8;
    const Area area{4, top, width - 4, height - footer_height - 4};
    place_states(l, f, pfsm, usage, state_numbers, area);
    place_transitions(l, pfsm, usage);
    place_labels(l, f, area);
    const std::string notes = notes_of(l);
    l.footer_lines = footer_lines(notes, f, usage, width - 24);
    l.footer_top = height - static_cast<float>(l.footer_lines.size()) * line - 6;
    if (l.footer_lines.size() <= footer_lines(reserved, f, usage, width - 24).size()) break;
    reserved = notes;
  }
  return l;
}

}  // namespace sms::render
