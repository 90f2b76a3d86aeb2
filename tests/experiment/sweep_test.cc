// Budget sweeps and several assessments a design: the spec's two fields (validation, seeds,
// plan), the sweep layout of the tables (a one-budget sweep gives the classic run's designs and
// numbers, a stopped and killed sweep resumes to the uninterrupted tables), and the report's
// sweep analysis, figure and table.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>

#include "gtest/gtest.h"
#include "shepherd/common/seeds.h"
#include "shepherd/engine/engine.h"
#include "shepherd/experiment/runner.h"
#include "shepherd/experiment/spec.h"
#include "shepherd/report/report.h"
#include "shepherd/report/sweep.h"
#include "test_util.h"
#include "xml_check.h"

namespace shepherd::experiment {
namespace {

constexpr const char* kBase = R"(
name: "sweep-test"
seed: 5
scenarios: ["aggregation-c1"]
methods: ["evocmy", "manual"]
runs: 2
evolution { population: 4 elites: 1 seeds_per_generation: 2 }
simulation { control_steps: 200 }
)";

Experiment Parse(const std::string& extra) {
  auto e = ParseExperiment(std::string(kBase) + extra, "s.txtpb");
  EXPECT_TRUE(e.ok()) << e.status();
  return e.ok() ? *e : Experiment{};
}

std::string ErrorOf(const std::string& extra) {
  auto e = ParseExperiment(std::string(kBase) + extra, "s.txtpb");
  return e.ok() ? "" : std::string(e.status().message());
}

TEST(SweepSpec, BadBudgetsAndAssessmentsAreNamedInOneLine) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"budgets: [16, 8]", "s.txtpb: budgets must be strictly increasing: 8 follows 16"},
      {"budgets: [8, 8]", "s.txtpb: budgets must be strictly increasing: 8 follows 8"},
      {"budgets: [0, 8]", "s.txtpb: budgets: must be > 0, got 0"},
      {"budgets: [-3]", "s.txtpb: budgets: must be > 0, got -3"},
      {"budgets: [1000000001]", "s.txtpb: budgets: must be at most 1000000000, got 1000000001"},
      {"budget: 8 budgets: [16]", "s.txtpb: set budget or budgets, not both"},
      {"budgets: [1,2,3,4,5,6,7,8,9,10,11,12,13,14,15,16,17]", "s.txtpb: budgets: at most 16 budgets, got 17"},
      {"assessments_per_design: -1", "s.txtpb: assessments_per_design must be in 1..100"},
      {"assessments_per_design: 101", "s.txtpb: assessments_per_design must be in 1..100"},
  };
  for (const auto& [extra, message] : cases) {
    const std::string error = ErrorOf(extra);
    EXPECT_EQ(error, message) << extra;
    EXPECT_EQ(error.find('\n'), std::string::npos);
  }
}

TEST(SweepSpec, FieldsAndLayout) {
  const Experiment classic = Parse("budget: 16");
  EXPECT_FALSE(classic.sweep_layout);
  EXPECT_EQ(classic.budgets, std::vector<std::int64_t>{16});
  EXPECT_EQ(classic.assessments, 1);
  // The defaults are not written back: a classic spec's canonical text is what it was.
  EXPECT_EQ(CanonicalText(classic).find("assessments_per_design"), std::string::npos);
  EXPECT_EQ(CanonicalText(classic).find("budgets"), std::string::npos);
  const Experiment sweep = Parse("budgets: [8, 16]");
  EXPECT_TRUE(sweep.sweep_layout);
  EXPECT_EQ(sweep.budget, 16);
  EXPECT_EQ(sweep.assessments, 1);
  const Experiment repeated = Parse("budget: 16 assessments_per_design: 3");
  EXPECT_TRUE(repeated.sweep_layout);
  EXPECT_EQ(repeated.budgets, std::vector<std::int64_t>{16});
}

TEST(SweepSpec, PlanAndSeeds) {
  const Experiment e = Parse("budgets: [8, 16] assessments_per_design: 3");
  const std::vector<PlannedRun> plan = Plan(e);
  // Per run: evocmy at each budget, manual once (with the first budget).
  ASSERT_EQ(plan.size(), 6u);
  const auto scenario = e.scenarios[0];
  std::set<std::uint64_t> assessment_seeds;
  for (const PlannedRun& p : plan) {
    ASSERT_EQ(p.assessment_seeds.size(), 3u);
    for (int a = 1; a <= 3; ++a) {
      const int index = (p.run - 1) * 3 + a;
      EXPECT_EQ(p.assessment_seeds[a - 1],
                ClampSeedForExport(DeriveSeed(5, "assess/aggregation-c1", index)));
      assessment_seeds.insert(p.assessment_seeds[a - 1]);
    }
    if (p.method == Method::kEvoCmy) {
      // The same design-run seed at every budget (common random numbers).
      EXPECT_EQ(p.run_seed, DesignRunSeed(e, p.method, scenario, p.run));
      EXPECT_EQ(RunKey(e, p), "evocmy-aggregation-c1-b" + std::to_string(p.budget) + "-" + std::to_string(p.run));
      EXPECT_EQ(JobSpecFor(e, p).budget(), p.budget);
    } else {
      EXPECT_EQ(p.budget, 0);
      EXPECT_EQ(RunKey(e, p), "manual-aggregation-c1-" + std::to_string(p.run));
    }
  }
  EXPECT_EQ(assessment_seeds.size(), 6u);  // 2 runs x 3, shared by the methods and budgets
  EXPECT_EQ(plan[0].method, Method::kManual);  // display order; budgets increasing
  EXPECT_EQ(plan[1].budget, 8);
  EXPECT_EQ(plan[2].budget, 16);
  EXPECT_EQ(plan[3].run, 2);
  // One assessment a design: the classic seeds (index = run).
  const Experiment one = Parse("budget: 16");
  for (const PlannedRun& p : Plan(one)) {
    ASSERT_EQ(p.assessment_seeds.size(), 1u);
    EXPECT_EQ(p.assessment_seeds[0], AssessmentSeed(one, scenario, p.run));
  }
}

TEST(SweepSpec, ThePresetsEnginesAcceptEveryBudget) {
  auto e = LoadExperimentFile(testing::SourceDir() + "/configs/experiments/sweep.txtpb");
  ASSERT_TRUE(e.ok()) << e.status();
  EXPECT_EQ(e->budgets, (std::vector<std::int64_t>{1000, 4000, 16000}));
  EXPECT_EQ(e->assessments, 3);
  int automatic = 0;
  for (const PlannedRun& p : Plan(*e)) {
    if (!IsAutomatic(p.method) || p.run != 1) continue;
    auto engine = engine::CreateEngine(EngineConfigFor(*e, p));
    EXPECT_TRUE(engine.ok()) << RunKey(*e, p) << ": " << engine.status();
    ++automatic;
  }
  EXPECT_EQ(automatic, 3 * 2 * 3);  // scenarios x methods x budgets
}

TEST(SweepRun, ABudgetAnEngineRefusesStopsTheExperimentBeforeAnyWork) {
  auto e = ParseExperiment(std::string(kBase) + "methods: [\"pistacchio\"] budgets: [30, 200] frace { iterations: 1 }",
                           "s.txtpb");
  ASSERT_TRUE(e.ok()) << e.status();
  const auto dir = testing::TempFolder("sweep-refused") / "out";
  auto run = RunExperiment(*e, dir.string(), RunOptions{});
  ASSERT_FALSE(run.ok());
  EXPECT_EQ(std::string(run.status().message()).rfind("pistacchio at budget 30: engine: budget: 30 is too small", 0), 0u)
      << run.status();
  EXPECT_FALSE(std::filesystem::exists(dir));
}

TEST(SweepRun, OneBudgetSweepGivesTheClassicDesignsAndNumbers) {
  const Experiment classic = Parse("budget: 16");
  const Experiment sweep = Parse("budgets: [16]");
  const auto a = testing::TempFolder("sweep-classic");
  const auto b = testing::TempFolder("sweep-one");
  RunOptions options;
  ASSERT_TRUE(RunExperiment(classic, a.string(), options).ok());
  ASSERT_TRUE(RunExperiment(sweep, b.string(), options).ok());
  auto ta = ReadResults(a.string(), true);
  auto tb = ReadResults(b.string(), true);
  ASSERT_TRUE(ta.ok() && tb.ok());
  EXPECT_EQ(ta->layout, TableLayout::kClassic);
  EXPECT_EQ(tb->layout, TableLayout::kSweep);
  EXPECT_EQ(testing::ReadFile(b / "evaluations.csv").substr(0, 30), "method,scenario,budget,run,tas");
  ASSERT_EQ(ta->evaluations.size(), tb->evaluations.size());
  for (size_t i = 0; i < ta->evaluations.size(); ++i) {
    EXPECT_EQ(tb->evaluations[i].budget, 16);
    EXPECT_EQ(ta->evaluations[i].seed, tb->evaluations[i].seed);
    EXPECT_EQ(ta->evaluations[i].cost, tb->evaluations[i].cost);
  }
  ASSERT_EQ(ta->designs.size(), tb->designs.size());
  for (size_t i = 0; i < ta->designs.size(); ++i) {
    EXPECT_EQ(ta->designs[i].seed, tb->designs[i].seed);
    const double ea = ta->designs[i].estimated_cost, eb = tb->designs[i].estimated_cost;
    EXPECT_TRUE(ea == eb || (std::isnan(ea) && std::isnan(eb))) << ea << " " << eb;
    EXPECT_EQ(ta->designs[i].design_file.ends_with(".genome") ? "" : ta->designs[i].design,
              tb->designs[i].design_file.ends_with(".genome") ? "" : tb->designs[i].design);
    // Only the name of the design's file differs (the budget is in a sweep's run key).
    EXPECT_EQ(testing::ReadFile(a / ta->designs[i].design_file),
              testing::ReadFile(b / tb->designs[i].design_file));
  }
  ASSERT_EQ(ta->assessments.size(), tb->assessments.size());
  for (size_t i = 0; i < ta->assessments.size(); ++i) {
    EXPECT_EQ(ta->assessments[i].seed, tb->assessments[i].seed);
    EXPECT_EQ(ta->assessments[i].cost, tb->assessments[i].cost);
    EXPECT_EQ(tb->assessments[i].assessment, 1);
  }
}

TEST(SweepRun, StoppedAndKilledSweepResumesToTheUninterruptedTables) {
  const Experiment e = Parse("budgets: [8, 16] assessments_per_design: 2");
  const auto dir = testing::TempFolder("sweep-resume");
  RunOptions options;
  options.threads = 2;
  options.stop_after_runs = 3;  // run 1: manual, evocmy at 8, evocmy at 16
  auto first = RunExperiment(e, dir.string(), options);
  ASSERT_TRUE(first.ok()) << first.status();
  EXPECT_EQ(first->planned, 6);
  EXPECT_EQ(first->done_now, 3);
  // A kill while the last run's assessments were written: its second one is half a line.
  std::string assessment = testing::ReadFile(dir / "assessment.csv");
  assessment.resize(assessment.size() - 1);
  assessment.resize(assessment.rfind('\n') + 1 + 12);
  std::ofstream(dir / "assessment.csv", std::ios::binary | std::ios::trunc) << assessment;
  // And leftovers of the next design run's evaluations.
  std::ofstream(dir / "evaluations.csv", std::ios::binary | std::ios::app)
      << "evocmy,aggregation-c1,8,2,0,0,0,123,0.5,0.5\nevocmy,aggregation-c1,8,2,1,0,1,4";

  options.stop_after_runs = -1;
  auto second = RunExperiment(e, dir.string(), options);
  ASSERT_TRUE(second.ok()) << second.status();
  EXPECT_EQ(second->already_done, 2);
  EXPECT_EQ(second->done_now, 4);

  const auto fresh = testing::TempFolder("sweep-resume-fresh");
  options.threads = 1;
  ASSERT_TRUE(RunExperiment(e, fresh.string(), options).ok());
  for (const char* name : {"designs.csv", "evaluations.csv", "assessment.csv"}) {
    EXPECT_EQ(testing::ReadFile(dir / name), testing::ReadFile(fresh / name)) << name;
  }
  auto t = ReadResults(fresh.string(), true);
  ASSERT_TRUE(t.ok());
  EXPECT_EQ(t->assessments.size(), 12u);  // 6 runs x 2
  EXPECT_EQ(t->designs.size(), 6u);
}

std::vector<std::string> SortedLines(const std::string& text) {
  std::vector<std::string> lines;
  size_t start = 0;
  for (size_t end; (end = text.find('\n', start)) != std::string::npos; start = end + 1) {
    lines.push_back(text.substr(start, end - start));
  }
  std::sort(lines.begin(), lines.end());
  return lines;
}

TEST(SweepRun, ASweepGrowsByBudgetsAndNothingElse) {
  const auto dir = testing::TempFolder("sweep-grow");
  RunOptions options;
  ASSERT_TRUE(RunExperiment(Parse("budgets: [8]"), dir.string(), options).ok());
  auto grown = RunExperiment(Parse("budgets: [8, 16]"), dir.string(), options);
  ASSERT_TRUE(grown.ok()) << grown.status();
  EXPECT_EQ(grown->already_done, 4);  // manual and evocmy at 8, 2 runs
  EXPECT_EQ(grown->done_now, 2);      // evocmy at 16
  // The same rows as the two-budget sweep made at once (in another order).
  const auto fresh = testing::TempFolder("sweep-grow-fresh");
  ASSERT_TRUE(RunExperiment(Parse("budgets: [8, 16]"), fresh.string(), options).ok());
  for (const char* name : {"designs.csv", "evaluations.csv", "assessment.csv", "experiment.txtpb"}) {
    EXPECT_EQ(SortedLines(testing::ReadFile(dir / name)), SortedLines(testing::ReadFile(fresh / name))) << name;
  }
  // Dropping a budget, or changing anything else, is another experiment.
  for (const char* other : {"budgets: [16]", "budgets: [8, 16] assessments_per_design: 2", "budget: 8"}) {
    auto refused = RunExperiment(Parse(other), dir.string(), options);
    ASSERT_FALSE(refused.ok()) << other;
    EXPECT_EQ(refused.status().code(), absl::StatusCode::kFailedPrecondition) << other;
  }
}

// A hand-made sweep folder's tables: Manual's assessment costs 0.5..0.8, EvoCMY above them
// at budget 100 and below at budget 200 (each design the mean of two assessments).
ResultsTables Tables() {
  ResultsTables t;
  t.layout = TableLayout::kSweep;
  auto assess = [&](const std::string& m, std::int64_t budget, int run, int a, double cost) {
    AssessmentRow r;
    r.method = m, r.scenario = "herding-c1", r.budget = budget, r.run = run, r.assessment = a;
    r.seed = static_cast<std::uint64_t>(run * 10 + a), r.score = cost, r.cost = cost;
    t.assessments.push_back(r);
  };
  auto design = [&](const std::string& m, std::int64_t budget, int run) {
    DesignRow d;
    d.method = m, d.scenario = "herding-c1", d.budget = budget, d.run = run;
    t.designs.push_back(d);
  };
  design("manual", 0, 1), design("manual", 0, 2);
  assess("manual", 0, 1, 1, 0.5), assess("manual", 0, 1, 2, 0.6);
  assess("manual", 0, 2, 1, 0.7), assess("manual", 0, 2, 2, 0.8);
  for (std::int64_t budget : {100, 200}) {
    for (int run = 1; run <= 2; ++run) {
      design("evocmy", budget, run);
      EvaluationRow r;
      r.method = "evocmy", r.scenario = "herding-c1", r.budget = budget, r.run = run;
      t.evaluations.push_back(r);
    }
  }
  assess("evocmy", 100, 1, 1, 0.8), assess("evocmy", 100, 1, 2, 1.0);  // 0.9
  assess("evocmy", 100, 2, 1, 0.7), assess("evocmy", 100, 2, 2, 0.7);  // 0.7
  assess("evocmy", 200, 1, 1, 0.1), assess("evocmy", 200, 1, 2, 0.3);  // 0.2
  assess("evocmy", 200, 2, 1, 0.3), assess("evocmy", 200, 2, 2, 0.3);  // 0.3
  return t;
}

TEST(SweepAnalysis, PointsBandsAndTheBudgetThatPassesManual) {
  const auto sweep = BudgetSweep(Tables());
  ASSERT_EQ(sweep.size(), 1u);
  const SweepScenario& s = sweep[0];
  EXPECT_EQ(s.scenario, "herding-c1");
  ASSERT_TRUE(s.manual.has_value());
  EXPECT_FALSE(s.rwalk.has_value());
  EXPECT_EQ(s.manual->n, 4);
  EXPECT_DOUBLE_EQ(s.manual->median, 0.65);
  EXPECT_DOUBLE_EQ(s.manual->q1, 0.55);  // Tukey's hinges, as the box-plots
  EXPECT_DOUBLE_EQ(s.manual->q3, 0.75);
  ASSERT_EQ(s.automatic.size(), 1u);
  const SweepMethod& m = s.automatic[0];
  ASSERT_EQ(m.points.size(), 2u);
  EXPECT_EQ(m.points[0].budget, 100);
  EXPECT_DOUBLE_EQ(m.points[0].cost.median, 0.8);  // mean of 0.9 and 0.7
  EXPECT_DOUBLE_EQ(m.points[1].cost.median, 0.25);
  ASSERT_TRUE(m.passes_manual_at.has_value());
  EXPECT_EQ(*m.passes_manual_at, 200);
  // R: wilcox.test(c(0.2, 0.3), c(0.5, 0.6, 0.7, 0.8), alternative = "less")$p.value = 1/15
  EXPECT_TRUE(m.passes_test.exact);
  EXPECT_NEAR(m.passes_test.p_value, 1.0 / 15.0, 1e-12);
  EXPECT_DOUBLE_EQ(m.passes_test.statistic, 0.0);
  // Budget 100: 0.9 is above every Manual value, 0.7 ties one (normal approximation).
  EXPECT_FALSE(m.points[0].versus_manual.exact);
  EXPECT_GT(m.points[0].versus_manual.p_value, 0.5);
}

TEST(SweepAnalysis, ClassicViewKeepsTheLargestBudgetWithMeans) {
  const ResultsTables view = ClassicView(Tables());
  EXPECT_EQ(view.layout, TableLayout::kClassic);
  EXPECT_EQ(LargestBudget(Tables()), 200);
  EXPECT_EQ(view.designs.size(), 4u);       // manual 2, evocmy at 200: 2
  EXPECT_EQ(view.evaluations.size(), 2u);
  ASSERT_EQ(view.assessments.size(), 4u);   // one row a design
  EXPECT_DOUBLE_EQ(view.assessments[0].cost, 0.55);
  EXPECT_DOUBLE_EQ(view.assessments[2].cost, 0.2);
  EXPECT_DOUBLE_EQ(view.assessments[3].cost, 0.3);
  for (const AssessmentRow& a : view.assessments) EXPECT_NE(a.budget, 100);
}

TEST(SweepReport, FigureAndTableOfASweepFolder) {
  const Report r = BuildReport(Tables(), 0.95, "sweep");
  ASSERT_EQ(r.sweep_svgs.size(), 1u);
  EXPECT_EQ(r.sweep_svgs[0].first, "herding-c1");
  const auto svg = testing::ParseXml(r.sweep_svgs[0].second);
  ASSERT_EQ(svg.error, "");
  ASSERT_NE(svg.FindById("sweep-herding-c1"), nullptr);
  EXPECT_EQ(svg.CountWith("circle", "class", "point"), 2);
  EXPECT_EQ(svg.CountWith("circle", "class", "passes"), 1);
  EXPECT_EQ(svg.CountWith("rect", "data-method", "manual"), 1);
  EXPECT_EQ(svg.CountWith("line", "class", "band-median"), 1);
  const auto page = testing::ParseXml(r.html);
  ASSERT_EQ(page.error, "");
  EXPECT_NE(page.FindById("sweep-table"), nullptr);
  EXPECT_NE(page.FindById("sweep-herding-c1"), nullptr);
  EXPECT_NE(r.summary_text.find("herding-c1       EvoCMY      200, p = 0.06667 (exact)"), std::string::npos)
      << r.summary_text;
  // sweep.csv: header, Manual, two EvoCMY budgets.
  EXPECT_EQ(std::count(r.sweep_csv.begin(), r.sweep_csv.end(), '\n'), 4);
  // A classic folder has no sweep section.
  ResultsTables classic = Tables();
  classic.layout = TableLayout::kClassic;
  EXPECT_TRUE(BuildReport(ClassicView(classic), 0.95, "c").sweep_svgs.empty());
}

}  // namespace
}  // namespace shepherd::experiment
