// `aislebench arm fk|ik`: the analytic TIAGo arm at the command line, for tuning presets by hand
// as the reference project's team did. fk prints arm_7_link and the grasp point in base_link; ik
// prints a joint solution for a grasp-point target, or "unreachable" with exit code 1.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "robot/api/input_error.hpp"
#include "robot/arm/arm_ik.hpp"
#include "robot/arm/arm_params.hpp"
#include "tool/commands.hpp"

namespace ab::cli {
namespace {

constexpr int kExitUnreachable = 1;

[[noreturn]] void bad(const std::string& flag, const std::string& message) {
  throw InputError("command line", 0, flag, message);
}

// "a,b,c" → exactly n numbers.
std::vector<double> numbers(const std::string& text, std::size_t n, const std::string& flag) {
  std::vector<double> out;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = std::min(text.find(',', start), text.size());
    const std::string piece = text.substr(start, comma - start);
    char* end = nullptr;
    const double v = std::strtod(piece.c_str(), &end);
    if (piece.empty() || *end != '\0' || !std::isfinite(v))
      bad(flag, "expected a number, got '" + piece + "'");
    out.push_back(v);
    start = comma + 1;
  }
  if (out.size() != n)
    bad(flag, "expected " + std::to_string(n) + " comma-separated numbers, got " +
                  std::to_string(out.size()));
  return out;
}

void checkLimit(const JointSpec& j, double v, const std::string& flag) {
  if (v < j.lower || v > j.upper)
    bad(flag, j.name + " = " + std::to_string(v) + " is outside its limits [" +
                  std::to_string(j.lower) + ", " + std::to_string(j.upper) + "]");
}

void printPose(const Eigen::Isometry3d& t) {
  Eigen::Quaterniond q(t.linear());
  if (q.w() < 0) q.coeffs() = -q.coeffs();  // one sign, so equal poses print equal
  const Eigen::Vector3d p = t.translation();
  std::printf("%.9f %.9f %.9f %.9f %.9f %.9f %.9f\n", p.x(), p.y(), p.z(), q.x(), q.y(), q.z(),
              q.w());
}

}  // namespace

Command addArmCommand(CLI::App& app, const Context&) {
  struct Args {
    double torso_m = 0.35;
    std::string joints;
    std::string target;
    std::string approach;
    std::uint64_t seed = 1;
  };
  auto args = std::make_shared<Args>();
  CLI::App* sub = app.add_subcommand("arm", "TIAGo arm kinematics (base_link frame, metres, rad)");
  sub->require_subcommand(1);
  CLI::App* fk = sub->add_subcommand(
      "fk", "Print the poses of arm_7_link and of the grasp point: x y z qx qy qz qw per line");
  fk->add_option("--torso", args->torso_m, "Torso lift (m), 0..0.35")->required();
  fk->add_option("--joints", args->joints, "arm_1..arm_7 (rad): q1,...,q7")->required();
  CLI::App* ik = sub->add_subcommand(
      "ik",
      "Print arm_1..arm_7 (q1,...,q7) placing the grasp point at the target; exit 1 and "
      "'unreachable' when no solution is found");
  ik->add_option("--torso", args->torso_m, "Torso lift (m), 0..0.35")->required();
  ik->add_option("--target", args->target, "Grasp point x,y,z in base_link (m)")->required();
  ik->add_option("--approach", args->approach,
                 "Optional direction the fingers point, ax,ay,az in base_link");
  ik->add_option("--seed", args->seed, "Seed of the random restarts");
  return {sub, [args, fk] {
            const ArmModel model = tiagoSteelArm();
            checkLimit(model.joints[0], args->torso_m, "--torso");
            JointVector q = JointVector::Zero();
            q[0] = args->torso_m;
            if (fk->parsed()) {
              const std::vector<double> v = numbers(args->joints, 7, "--joints");
              for (int i = 0; i < 7; ++i) {
                checkLimit(model.joints[i + 1], v[i], "--joints");
                q[i + 1] = v[i];
              }
              const ArmFrames f = forwardKinematics(model, q);
              printPose(f.link[7]);
              printPose(f.grasp);
              return kExitOk;
            }
            const std::vector<double> t = numbers(args->target, 3, "--target");
            IkTarget target;
            target.position_m = Eigen::Vector3d(t[0], t[1], t[2]);
            if (!args->approach.empty()) {
              const std::vector<double> a = numbers(args->approach, 3, "--approach");
              const Eigen::Vector3d d(a[0], a[1], a[2]);
              if (d.norm() < 1e-9) bad("--approach", "the direction must not be zero");
              target.approach = d.normalized();
            }
            // First guess: the reference project's arm_out preset (the arm stretched forward).
            const ArmParams presets;
            for (int i = 0; i < 7; ++i) q[i + 1] = presets.arm_out[i];
            const IkResult r = solveIk(model, target, q, args->seed);
            if (!r.reachable) {
              std::printf("unreachable: best grasp point %.4f m from the target",
                          r.position_error_m);
              if (target.approach) std::printf(", approach %.4f rad off", r.angle_error_rad);
              std::printf("\n");
              return kExitUnreachable;
            }
            for (int i = 1; i < kArmJointCount; ++i)
              std::printf("%s%.9f", i > 1 ? "," : "", r.q[i]);
            std::printf("\n");
            return kExitOk;
          }};
}

}  // namespace ab::cli
