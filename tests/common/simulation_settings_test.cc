// Every simulation setting's bounds, once: the one validator the simulator runs before an
// episode and the master runs at submit (through ValidateJobSpec).
#include "shepherd/common/simulation_settings.h"

#include <cmath>
#include <functional>
#include <limits>
#include <string>

#include "gtest/gtest.h"
#include "shepherd/job.pb.h"
#include "shepherd/job/settings_proto.h"

namespace shepherd {
namespace {

struct Bound {
  const char* field;
  std::function<void(SimulationSettings&)> set;
};

void ExpectAccepted(const std::vector<Bound>& cases) {
  for (const Bound& b : cases) {
    SimulationSettings s;
    b.set(s);
    EXPECT_TRUE(ValidateSimulationSettings(s).ok()) << b.field << ": " << ValidateSimulationSettings(s);
  }
}

void ExpectRefused(const std::vector<Bound>& cases) {
  for (const Bound& b : cases) {
    SimulationSettings s;
    b.set(s);
    const absl::Status st = ValidateSimulationSettings(s);
    ASSERT_EQ(st.code(), absl::StatusCode::kInvalidArgument) << b.field;
    const std::string message(st.message());
    EXPECT_EQ(message.rfind(std::string("simulation.") + b.field + " ", 0), 0u) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  }
}

TEST(SimulationSettingsTest, DefaultsAreValid) {
  EXPECT_TRUE(ValidateSimulationSettings(SimulationSettings{}).ok());
}

TEST(SimulationSettingsTest, EveryBoundIsInclusive) {
  ExpectAccepted({
      {"shepherds", [](auto& s) { s.shepherds = 0; }},
      {"sheep", [](auto& s) { s.sheep = 0; }},
      {"control_steps", [](auto& s) { s.control_steps = 0; }},
      {"control_period", [](auto& s) { s.control_period = 1e-9; }},
      {"control_period", [](auto& s) { s.control_period = kMaxControlPeriod; }},
      {"control_steps", [](auto& s) { s.control_steps = 100'000; }},
      {"shepherds + sheep", [](auto& s) { s.shepherds = 0, s.sheep = kMaxRobots; }},
      {"shepherds + sheep", [](auto& s) { s.shepherds = kMaxRobots, s.sheep = 0; }},
      {"shepherds + sheep", [](auto& s) { s.shepherds = 400, s.sheep = kMaxRobots - 400; }},
      {"physics_substeps", [](auto& s) { s.physics_substeps = 1; }},
      {"physics_substeps", [](auto& s) { s.physics_substeps = kMaxPhysicsSubsteps; }},
      {"velocity_iterations", [](auto& s) { s.velocity_iterations = 1; }},
      {"velocity_iterations", [](auto& s) { s.velocity_iterations = kMaxSolverIterations; }},
      {"position_iterations", [](auto& s) { s.position_iterations = 0; }},
      {"position_iterations", [](auto& s) { s.position_iterations = kMaxSolverIterations; }},
      {"camera_range", [](auto& s) { s.camera_range = 1e-9; }},
      {"noise", [](auto& s) { s.noise = false; }},
      {"sleeping", [](auto& s) { s.sleeping = false; }},
  });
}

TEST(SimulationSettingsTest, JustOutsideEveryBoundIsRefusedNamingTheField) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(kMaxPhysicsSubsteps, 100);
  EXPECT_EQ(kMaxSolverIterations, 100);
  EXPECT_EQ(kMaxRobots, 1000);
  EXPECT_EQ(kMaxControlSteps, 1'000'000);
  EXPECT_EQ(kMaxControlPeriod, 10.0);
  ExpectRefused({
      {"shepherds", [](auto& s) { s.shepherds = -1; }},
      {"shepherds", [](auto& s) { s.shepherds = kMaxRobots + 1; }},
      {"sheep", [](auto& s) { s.sheep = kMaxRobots + 1; }},
      {"sheep", [](auto& s) { s.sheep = 1'000'000; }},
      {"shepherds", [](auto& s) { s.shepherds = s.sheep = 2'000'000'000; }},  // no overflow
      {"shepherds + sheep", [](auto& s) { s.shepherds = 500, s.sheep = kMaxRobots - 499; }},
      {"control_steps", [](auto& s) { s.control_steps = kMaxControlSteps + 1; }},
      {"control_steps", [](auto& s) { s.control_steps = 2'000'000'000; }},
      {"control_period", [](auto& s) { s.control_period = kMaxControlPeriod * 1.0001; }},
      {"sheep", [](auto& s) { s.sheep = -1; }},
      {"control_steps", [](auto& s) { s.control_steps = -1; }},
      {"control_period", [](auto& s) { s.control_period = 0.0; }},
      {"control_period", [nan](auto& s) { s.control_period = nan; }},
      {"control_period", [inf](auto& s) { s.control_period = inf; }},
      {"physics_substeps", [](auto& s) { s.physics_substeps = 0; }},
      {"physics_substeps", [](auto& s) { s.physics_substeps = kMaxPhysicsSubsteps + 1; }},
      {"velocity_iterations", [](auto& s) { s.velocity_iterations = 0; }},
      {"velocity_iterations", [](auto& s) { s.velocity_iterations = kMaxSolverIterations + 1; }},
      {"position_iterations", [](auto& s) { s.position_iterations = -1; }},
      {"position_iterations", [](auto& s) { s.position_iterations = kMaxSolverIterations + 1; }},
      {"camera_range", [](auto& s) { s.camera_range = 0.0; }},
      {"camera_range", [nan](auto& s) { s.camera_range = nan; }},
      {"camera_range", [inf](auto& s) { s.camera_range = inf; }},
  });
}

TEST(SimulationSettingsTest, TheMessageIsOneLineWithTheValue) {
  SimulationSettings s;
  s.physics_substeps = 1000;
  EXPECT_EQ(ValidateSimulationSettings(s).message(),
            "simulation.physics_substeps must be in [1, 100], got 1000");
}

// What one evaluation may cost: each maximum alone is accepted (with the defaults), but not
// all at once; the product is bounded too.
TEST(SimulationSettingsTest, TheCostOfOneEpisodeIsBounded) {
  SimulationSettings s;
  s.control_steps = kMaxControlSteps;  // x 15 robots x 2 substeps = 3e7
  EXPECT_TRUE(ValidateSimulationSettings(s).ok());
  s.physics_substeps = kMaxPhysicsSubsteps;  // 1.5e9
  const absl::Status st = ValidateSimulationSettings(s);
  EXPECT_EQ(st.message(),
            "simulation.control_steps x (shepherds + sheep) x physics_substeps must be at most "
            "200000000 (about five minutes an evaluation), got 1500000000");
  s = SimulationSettings{};
  s.shepherds = 0;
  s.sheep = kMaxRobots;
  s.control_steps = static_cast<int>(kMaxRobotSubsteps / (kMaxRobots * s.physics_substeps));
  EXPECT_TRUE(ValidateSimulationSettings(s).ok());
  s.control_steps += 1;
  EXPECT_FALSE(ValidateSimulationSettings(s).ok());
}

TEST(SimulationSettingsTest, TheIssuesSettingsAreRefusedInOneLine) {
  SimulationSettings s;
  s.control_steps = 2'000'000'000;
  EXPECT_EQ(ValidateSimulationSettings(s).message(),
            "simulation.control_steps must be in [0, 1000000], got 2000000000");
  s = SimulationSettings{};
  s.sheep = 1'000'000;
  EXPECT_EQ(ValidateSimulationSettings(s).message(),
            "simulation.sheep must be in [0, 1000], got 1000000");
  s = SimulationSettings{};
  s.control_period = std::numeric_limits<double>::infinity();
  EXPECT_EQ(ValidateSimulationSettings(s).message(),
            "simulation.control_period must be in (0, 10] seconds, got inf");
}

TEST(SimulationSettingsTest, ProtoUnsetFieldsKeepTheDefaults) {
  const SimulationSettings defaults;
  const SimulationSettings s = SimulationSettingsFromProto(proto::SimulationSettings{});
  EXPECT_EQ(s.shepherds, defaults.shepherds);
  EXPECT_EQ(s.sheep, defaults.sheep);
  EXPECT_EQ(s.control_steps, defaults.control_steps);
  EXPECT_EQ(s.control_period, defaults.control_period);
  EXPECT_EQ(s.physics_substeps, defaults.physics_substeps);
  EXPECT_EQ(s.velocity_iterations, defaults.velocity_iterations);
  EXPECT_EQ(s.position_iterations, defaults.position_iterations);
  EXPECT_EQ(s.noise, defaults.noise);
  EXPECT_EQ(s.camera_range, defaults.camera_range);
  EXPECT_EQ(s.sleeping, defaults.sleeping);
}

TEST(SimulationSettingsTest, ProtoSetFieldsReplaceTheDefaults) {
  proto::SimulationSettings p;
  p.set_shepherds(3);
  p.set_sheep(0);
  p.set_control_steps(7);
  p.set_control_period(0.05);
  p.set_physics_substeps(4);
  p.set_velocity_iterations(8);
  p.set_position_iterations(0);
  p.set_noise(false);
  p.set_camera_range(0.6);
  const SimulationSettings s = SimulationSettingsFromProto(p);
  EXPECT_EQ(s.shepherds, 3);
  EXPECT_EQ(s.sheep, 0);
  EXPECT_EQ(s.control_steps, 7);
  EXPECT_EQ(s.control_period, 0.05);
  EXPECT_EQ(s.physics_substeps, 4);
  EXPECT_EQ(s.velocity_iterations, 8);
  EXPECT_EQ(s.position_iterations, 0);
  EXPECT_FALSE(s.noise);
  EXPECT_EQ(s.camera_range, 0.6);
  EXPECT_TRUE(s.sleeping);  // not on the wire: the simulator's default
}

}  // namespace
}  // namespace shepherd
