#include "planners/milp/horizon_model.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>

#include "core/angle.hpp"

namespace uavca {
namespace {

// One coordinate of a body at one step: a column of the model, or a constant (an intruder's
// predicted position), with the interval it is known to lie in (lo == hi for a constant).
struct Coordinate {
  std::optional<int> column;
  double lo = 0.0;
  double hi = 0.0;
};

Coordinate constant(double value) { return {std::nullopt, value, value}; }

struct BodyAt {
  Coordinate x, y;
};

Vec2 unit_or(Vec2 v, Vec2 fallback) {
  const double n = norm(v);
  return n > 1e-9 ? v / n : fallback;
}

// Counter-clockwise in the x-east / y-north frame.
Vec2 rotated(Vec2 v, double angle_rad) {
  const double c = std::cos(angle_rad);
  const double s = std::sin(angle_rad);
  return {c * v.x - s * v.y, s * v.x + c * v.y};
}

// Angle from the current heading to the nearest point of face j of an M-gon with a vertex on
// that heading: face j spans [2 pi j / M, 2 pi (j + 1) / M] counter-clockwise.
double face_distance_rad(int j, int sides) {
  if (j == 0 || j == sides - 1) return 0.0;
  const double step = 2.0 * kPi / sides;
  return std::min(step * j, 2.0 * kPi - step * (j + 1));
}

class Builder {
 public:
  Builder(HorizonModel& model, const Field& field, const MilpParams& params)
      : m_(model), p_(model.program), field_(field), params_(params) {}

  // Adds one agent's dynamics, speed, turn and minimum-speed constraints and goal cost; returns
  // where it is at every step (index k: after step k, k = 1 .. N; index 0 is now).
  std::vector<BodyAt> add_agent(const MilpAgent& agent, const Flight* reference) {
    const int steps = m_.steps;
    const double dt = m_.dt_s;
    const int sides = params_.polygon_sides;
    const double speed = agent.spec.speed_mps;
    const Vec2 heading =
        unit_or(agent.velocity_mps, unit_or(agent.goal_m - agent.position_m, {0, 1}));
    const Vec2 velocity_now = heading * speed;
    const Vec2 along = unit_or(agent.goal_m - agent.position_m, heading);
    const Vec2 right{along.y, -along.x};

    // Both polygons have a vertex on the current heading, so flying straight on is exactly
    // the current velocity, at full speed.
    std::vector<Vec2> normals;
    for (int j = 0; j < sides; ++j) {
      normals.push_back(rotated(heading, kPi / sides + 2.0 * kPi * j / sides));
    }
    const double cos_half = std::cos(kPi / sides);
    const double speed_face = speed * cos_half;
    // One step's turn at the maximum rate moves the velocity along a chord of the speed circle.
    const double chord =
        2.0 * speed * std::sin(std::min(agent.spec.max_turn_rate_rad_s * dt, kPi) / 2.0);
    const double turn_face = chord * cos_half;
    // The most a velocity of at least speed_face can turn in one step within the chord: the
    // faces it cannot have reached by step k are left out of the face selection.
    const double turn_per_step = 2.0 * std::asin(std::min(1.0, chord / (2.0 * speed_face)));
    const double window_floor = speed * std::cos(deg_to_rad(params_.window_deg));
    const double window_face_cos =
        std::cos(std::min(kPi, deg_to_rad(params_.window_deg) + kPi / sides) + 1e-9);

    HorizonModel::AgentColumns cols;
    cols.start_m = agent.position_m;
    std::vector<BodyAt> at;
    at.push_back({constant(agent.position_m.x), constant(agent.position_m.y)});
    for (int k = 0; k < steps; ++k) {
      const double reach = speed * dt * (k + 1);
      cols.vx.push_back(p_.add_column(-speed, speed, 0.0));
      cols.vy.push_back(p_.add_column(-speed, speed, 0.0));
      const double x_lo = agent.position_m.x - reach, x_hi = agent.position_m.x + reach;
      const double y_lo = agent.position_m.y - reach, y_hi = agent.position_m.y + reach;
      cols.x.push_back(p_.add_column(x_lo, x_hi, 0.0));
      cols.y.push_back(p_.add_column(y_lo, y_hi, 0.0));
      at.push_back({{cols.x.back(), x_lo, x_hi}, {cols.y.back(), y_lo, y_hi}});
    }

    for (int k = 0; k < steps; ++k) {
      const std::size_t ks = std::size_t(k);
      const int vx = cols.vx[ks], vy = cols.vy[ks];
      const int x = cols.x[ks], y = cols.y[ks];
      // 1) dynamics: p_{k+1} = p_k + v_k dt
      if (k == 0) {
        p_.add_row(agent.position_m.x, agent.position_m.x, {{x, 1.0}, {vx, -dt}});
        p_.add_row(agent.position_m.y, agent.position_m.y, {{y, 1.0}, {vy, -dt}});
      } else {
        p_.add_row(0.0, 0.0, {{x, 1.0}, {cols.x[ks - 1], -1.0}, {vx, -dt}});
        p_.add_row(0.0, 0.0, {{y, 1.0}, {cols.y[ks - 1], -1.0}, {vy, -dt}});
      }
      const bool windowed = params_.speed_model == SpeedModel::kWindow;
      const Vec2 ref = windowed && reference != nullptr && ks < reference->size()
                           ? unit_or((*reference)[ks], heading)
                           : heading;
      // 2) |v| <= speed, and 3) the turn: v_k - v_{k-1} inside the chord's polygon
      for (const Vec2 e : normals) {
        // Inside the window (heading within window_deg of ref) only the faces whose edge
        // overlaps the window can bind: their normals lie within window + pi/M of ref.
        if (!windowed || dot(e, ref) >= window_face_cos) {
          p_.add_row(-kNoBound, speed_face, {{vx, e.x}, {vy, e.y}});
        }
        if (k == 0) {
          p_.add_row(-kNoBound, turn_face + dot(e, velocity_now), {{vx, e.x}, {vy, e.y}});
        } else {
          p_.add_row(-kNoBound, turn_face,
                     {{vx, e.x}, {vy, e.y}, {cols.vx[ks - 1], -e.x}, {cols.vy[ks - 1], -e.y}});
        }
      }
      // 4) minimum speed: v_k on a face the heading can have reached by now, or near the
      // reference heading
      if (params_.speed_model == SpeedModel::kFaces) {
        add_face_selection(vx, vy, normals, speed_face, speed, turn_per_step * (k + 1));
      } else if (windowed) {
        p_.add_row(window_floor, kNoBound, {{vx, ref.x}, {vy, ref.y}});
      }
      // 5) the goal distance, in the frame of the line to the goal
      const double weight = k == steps - 1 ? 1.0 : params_.stage_weight;
      if (weight > 0.0) {
        for (const Vec2 axis : {along, right}) {
          const int t = p_.add_column(0.0, kNoBound, weight);
          const double g = dot(axis, agent.goal_m);
          p_.add_row(g, kNoBound, {{t, 1.0}, {x, axis.x}, {y, axis.y}});
          p_.add_row(-g, kNoBound, {{t, 1.0}, {x, -axis.x}, {y, -axis.y}});
          m_.goal_slacks.push_back({t, x, y, axis, g});
        }
      }
      // 6) the field's edge
      add_edge_rows(at[ks + 1]);
    }
    // The head-on tie-break: the end point's offset to the right of the goal line is rewarded.
    p_.add_cost(cols.x.back(), -params_.right_bias * right.x);
    p_.add_cost(cols.y.back(), -params_.right_bias * right.y);
    p_.add_objective_constant(params_.right_bias * dot(right, agent.goal_m));
    m_.agents.push_back(std::move(cols));
    return at;
  }

  // |x_a - x_b| >= d or |y_a - y_b| >= d, soft, as four big-M disjuncts of which at least one
  // holds. Disjuncts the reach intervals make impossible are left out, and so is the whole
  // disjunction when one disjunct holds wherever the two can be.
  void separate(const BodyAt& a, const BodyAt& b) {
    struct Disjunct {
      std::array<Term, 2> terms;
      int term_count = 0;
      double constant = 0.0;  // the part of the left-hand side that is known
      double lo = 0.0, hi = 0.0;
    };
    const auto make = [](const Coordinate& first, const Coordinate& second) {
      Disjunct dj;  // first - second >= d
      dj.lo = first.lo - second.hi;
      dj.hi = first.hi - second.lo;
      if (first.column) {
        dj.terms[std::size_t(dj.term_count++)] = {*first.column, 1.0};
      } else {
        dj.constant += first.lo;
      }
      if (second.column) {
        dj.terms[std::size_t(dj.term_count++)] = {*second.column, -1.0};
      } else {
        dj.constant -= second.lo;
      }
      return dj;
    };
    const std::array<Disjunct, 4> all{make(a.x, b.x), make(b.x, a.x), make(a.y, b.y),
                                      make(b.y, a.y)};
    const double d = params_.separation_m;
    std::vector<Disjunct> kept;
    for (const auto& dj : all) {
      if (dj.lo >= d) return;
      if (dj.hi >= d) kept.push_back(dj);
    }
    // None can hold: the intrusion cannot be avoided, so the least one is chosen among all.
    if (kept.empty()) kept.assign(all.begin(), all.end());

    HorizonModel::Separation sep;
    sep.slack = p_.add_column(0.0, kNoBound, params_.intrusion_weight);
    std::vector<Term> choose;
    for (const auto& dj : kept) {
      HorizonModel::Separation::Disjunct out;
      out.terms.assign(dj.terms.begin(), dj.terms.begin() + dj.term_count);
      out.constant = dj.constant;
      std::vector<Term> row = out.terms;
      row.push_back({sep.slack, 1.0});
      if (kept.size() > 1) {
        // Relaxed (binary 1) the row holds wherever the pair can be: big M = d - lo.
        const int relaxed = p_.add_binary();
        out.binary = relaxed;
        row.push_back({relaxed, d - dj.lo});
        choose.push_back({relaxed, 1.0});
      }
      p_.add_row(d - dj.constant, kNoBound, row);
      sep.disjuncts.push_back(std::move(out));
    }
    if (!choose.empty()) p_.add_row(-kNoBound, double(choose.size()) - 1.0, choose);
    m_.separations.push_back(std::move(sep));
  }

 private:
  void add_face_selection(int vx, int vy, const std::vector<Vec2>& normals, double speed_face,
                          double speed, double reachable_rad) {
    const int sides = int(normals.size());
    // e.v >= -speed anywhere in the polygon, so a face not chosen needs M = speed_face + speed.
    const double big_m = speed_face + speed;
    std::vector<int> faces;
    for (int j = 0; j < sides; ++j) {
      if (face_distance_rad(j, sides) <= reachable_rad + 1e-9) faces.push_back(j);
    }
    HorizonModel::FaceChoice choice{vx, vy, {}, {}};
    if (faces.size() == 1) {
      const Vec2 e = normals[std::size_t(faces.front())];
      p_.add_row(speed_face, kNoBound, {{vx, e.x}, {vy, e.y}});
      return;
    }
    std::vector<Term> one_of;
    for (const int j : faces) {
      const Vec2 e = normals[std::size_t(j)];
      const int on_face = p_.add_binary();
      choice.binaries.push_back(on_face);
      choice.normals.push_back(e);
      one_of.push_back({on_face, 1.0});
      // e.v >= speed_face - M (1 - b)
      p_.add_row(speed_face - big_m, kNoBound, {{vx, e.x}, {vy, e.y}, {on_face, -big_m}});
    }
    p_.add_row(1.0, 1.0, one_of);
    m_.face_choices.push_back(std::move(choice));
  }

  // x >= margin and x <= size - margin (and y), soft, where the position can cross the line.
  void add_edge_rows(const BodyAt& at) {
    const double lo = params_.edge_margin_m;
    const double hi = field_.size_m - params_.edge_margin_m;
    HorizonModel::EdgeSlack edge;
    for (const Coordinate& c : {at.x, at.y}) {
      if (!c.column || (c.lo >= lo && c.hi <= hi)) continue;
      if (edge.bounds.empty()) edge.slack = p_.add_column(0.0, kNoBound, params_.intrusion_weight);
      if (c.lo < lo) p_.add_row(lo, kNoBound, {{*c.column, 1.0}, {edge.slack, 1.0}});
      if (c.hi > hi) p_.add_row(-kNoBound, hi, {{*c.column, 1.0}, {edge.slack, -1.0}});
      edge.bounds.push_back({*c.column, lo, hi});
    }
    if (!edge.bounds.empty()) m_.edge_slacks.push_back(std::move(edge));
  }

  HorizonModel& m_;
  MixedIntegerProgram& p_;
  const Field& field_;
  const MilpParams& params_;
};

}  // namespace

HorizonModel build_horizon_model(std::span<const MilpAgent> agents,
                                 std::span<const Track> intruders, const Field& field,
                                 const MilpParams& params, std::span<const Flight> references) {
  HorizonModel model;
  model.steps = params.steps();
  model.dt_s = params.dt_s;
  model.separation_m = params.separation_m;
  Builder build(model, field, params);
  std::vector<std::vector<BodyAt>> agent_at;
  for (std::size_t a = 0; a < agents.size(); ++a) {
    agent_at.push_back(
        build.add_agent(agents[a], a < references.size() ? &references[a] : nullptr));
  }
  for (int k = 1; k <= model.steps; ++k) {
    const std::size_t ks = std::size_t(k);
    for (std::size_t a = 0; a < agents.size(); ++a) {
      for (std::size_t b = a + 1; b < agents.size(); ++b) {
        build.separate(agent_at[a][ks], agent_at[b][ks]);
      }
      for (const Track& t : intruders) {
        const Vec2 q = t.position_m + t.velocity_mps * (model.dt_s * k);
        build.separate(agent_at[a][ks], {constant(q.x), constant(q.y)});
      }
    }
  }
  return model;
}

std::vector<double> complete_solution(const HorizonModel& model, std::span<const Flight> flights) {
  const auto& program = model.program;
  std::vector<double> x(std::size_t(program.columns()), 0.0);
  const auto value = [&x](int column) -> double& { return x[std::size_t(column)]; };
  // 1) the flights, integrated from where each agent is
  for (std::size_t a = 0; a < model.agents.size() && a < flights.size(); ++a) {
    const auto& cols = model.agents[a];
    const Flight& flight = flights[a];
    if (flight.empty()) continue;
    Vec2 p = cols.start_m;
    for (std::size_t k = 0; k < cols.x.size(); ++k) {
      const Vec2 v = flight[std::min(k, flight.size() - 1)];
      p += v * model.dt_s;
      value(cols.vx[k]) = v.x;
      value(cols.vy[k]) = v.y;
      value(cols.x[k]) = p.x;
      value(cols.y[k]) = p.y;
    }
  }
  // 2) what follows from them
  for (const auto& f : model.face_choices) {
    const Vec2 v{value(f.vx), value(f.vy)};
    std::size_t best = 0;
    for (std::size_t j = 0; j < f.normals.size(); ++j) {
      if (dot(f.normals[j], v) > dot(f.normals[best], v)) best = j;
    }
    for (std::size_t j = 0; j < f.binaries.size(); ++j) value(f.binaries[j]) = j == best ? 1 : 0;
  }
  for (const auto& g : model.goal_slacks) {
    value(g.slack) = std::abs(g.axis.x * value(g.x) + g.axis.y * value(g.y) - g.target);
  }
  for (const auto& e : model.edge_slacks) {
    double worst = 0.0;
    for (const auto& b : e.bounds) {
      worst = std::max({worst, b.lo - value(b.column), value(b.column) - b.hi});
    }
    value(e.slack) = worst;
  }
  for (const auto& s : model.separations) {
    std::size_t best = 0;
    double best_lhs = -kNoBound;
    for (std::size_t j = 0; j < s.disjuncts.size(); ++j) {
      double lhs = s.disjuncts[j].constant;
      for (const Term& t : s.disjuncts[j].terms) lhs += t.coefficient * value(t.column);
      if (lhs > best_lhs) {
        best_lhs = lhs;
        best = j;
      }
    }
    value(s.slack) = std::max(0.0, model.separation_m - best_lhs);
    for (std::size_t j = 0; j < s.disjuncts.size(); ++j) {
      if (s.disjuncts[j].binary) value(*s.disjuncts[j].binary) = j == best ? 0 : 1;
    }
  }
  return x;
}

std::vector<Vec2> planned_positions(const HorizonModel& model, std::span<const double> values,
                                    std::size_t agent) {
  const auto& c = model.agents[agent];
  std::vector<Vec2> out;
  for (std::size_t k = 0; k < c.x.size(); ++k) {
    out.push_back({values[std::size_t(c.x[k])], values[std::size_t(c.y[k])]});
  }
  return out;
}

Flight planned_velocities(const HorizonModel& model, std::span<const double> values,
                          std::size_t agent) {
  const auto& c = model.agents[agent];
  Flight out;
  for (std::size_t k = 0; k < c.vx.size(); ++k) {
    out.push_back({values[std::size_t(c.vx[k])], values[std::size_t(c.vy[k])]});
  }
  return out;
}

double max_intrusion_m(const HorizonModel& model, std::span<const double> values) {
  double worst = 0.0;
  for (const auto& s : model.separations) worst = std::max(worst, values[std::size_t(s.slack)]);
  return worst;
}

}  // namespace uavca
