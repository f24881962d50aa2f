// The optimiser registry (registry.hpp): the table, lookup, validation from the entries'
// minimum populations, dispatch, and MethodOptions' NAFSA knobs reaching NafsaOptions.
#include <set>
#include <string>

#include <gtest/gtest.h>

#include "fogcal/optim/nafsa.hpp"
#include "fogcal/optim/optimiser.hpp"
#include "fogcal/optim/pagmo_peers.hpp"
#include "fogcal/optim/registry.hpp"
#include "test_support.hpp"

namespace fogcal::optim {
namespace {

/// The sphere in [-2, 2]^3 with residuals r = x, so that every method can run on it.
Problem sphere_with_residuals() {
  Problem p = test::sphere(3, 2.0);
  p.set_residuals([](const Eigen::VectorXd& x, Eigen::VectorXd& r) { r = x; }, 3);
  return p;
}

TEST(Registry, EveryMethodOnceOursFirstLmLast) {
  const auto& registry = optimiser_registry();
  ASSERT_EQ(registry.size(), 11u);
  std::set<std::string_view> names;
  for (const MethodInfo& m : registry) {
    EXPECT_TRUE(names.insert(m.name).second) << "duplicate " << m.name;
    EXPECT_FALSE(m.description.empty()) << m.name;
    EXPECT_EQ(m.description.find('\n'), std::string_view::npos) << m.name;  // one line
    EXPECT_NE(m.run, nullptr) << m.name;
    EXPECT_GE(m.min_population, 1) << m.name;
  }
  EXPECT_EQ(registry[0].name, "nafsa");
  EXPECT_EQ(registry[1].name, "oafsa");
  EXPECT_EQ(registry[2].name, "safsa");
  for (int i = 0; i < 3; ++i) EXPECT_EQ(registry[i].family, MethodFamily::fish_swarm);
  EXPECT_EQ(registry.back().name, "lm");
  EXPECT_TRUE(registry.back().needs_residuals);
  for (std::size_t i = 0; i + 1 < registry.size(); ++i) EXPECT_FALSE(registry[i].needs_residuals);
  EXPECT_EQ(method_choices(),
            "nafsa | oafsa | safsa | pso | de | sade | cmaes | abc | gwo | xnes | lm");
}

TEST(Registry, AvailableMethodsComeFromTheTable) {
  const auto all = available_methods();
  ASSERT_EQ(all.size(), optimiser_registry().size());
  for (std::size_t i = 0; i < all.size(); ++i) EXPECT_EQ(all[i], optimiser_registry()[i].name);
  const auto plain = available_methods(test::sphere(2));
  EXPECT_EQ(plain.size(), all.size() - 1);  // no lm without residuals
  EXPECT_EQ(available_methods(sphere_with_residuals()), all);
  std::vector<std::string> pagmo;
  for (const MethodInfo& m : optimiser_registry()) {
    if (m.family == MethodFamily::pagmo) pagmo.emplace_back(m.name);
  }
  EXPECT_EQ(pagmo_algorithms(), pagmo);
  EXPECT_EQ(pagmo.size(), 7u);
}

TEST(Registry, FindMethodNamesTheField) {
  EXPECT_EQ(find_method("cmaes").name, "cmaes");
  EXPECT_EQ(find_method("sade").min_population, 7);
  test::expect_option_error([] { find_method("simplex", "methods"); }, "methods");
  try {
    find_method("simplex");
    ADD_FAILURE() << "no OptionError";
  } catch (const OptionError& e) {
    EXPECT_NE(std::string(e.what()).find("'method'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(method_choices()), std::string::npos) << e.what();
  }
}

TEST(Registry, ValidationUsesTheEntrysMinimumPopulation) {
  for (const MethodInfo& m : optimiser_registry()) {
    MethodOptions o;
    o.method = std::string(m.name);
    o.population = m.min_population;
    EXPECT_NO_THROW(o.validate()) << m.name;
    o.population = m.min_population - 1;
    test::expect_option_error([&] { o.validate(); }, "population");
  }
  // the pagmo peers' own options read the same minimum
  PagmoOptions po;
  po.algorithm = "sade";
  po.population = 7;
  EXPECT_NO_THROW(po.validate());
  po.population = 6;
  test::expect_option_error([&] { po.validate(); }, "population");
  po.algorithm = "nafsa";  // in the registry, but not a pagmo2 algorithm
  test::expect_option_error([&] { po.validate(); }, "algorithm");
}

TEST(Registry, OptimiseRunsTheNamedEntry) {
  const Problem p = sphere_with_residuals();
  for (const MethodInfo& m : optimiser_registry()) {
    MethodOptions o;
    o.method = std::string(m.name);
    o.population = std::max(m.min_population, 8);
    o.stop = StopCriteria{};
    o.stop.max_evaluations = 300;
    const OptimResult r = optimise(p, o);
    EXPECT_EQ(r.method, m.name);
    EXPECT_LE(r.evaluations, 300);
  }
}

TEST(Registry, NafsaDefaultsOfMethodOptionsAreNafsaOptionsDefaults) {
  const MethodOptions m;
  const NafsaOptions n;
  EXPECT_EQ(m.cf_min, n.cf_min);
  EXPECT_EQ(m.cf_max, n.cf_max);
  EXPECT_EQ(m.try_number, n.try_number);
  EXPECT_EQ(m.visual.size(), n.visual.size());
  EXPECT_EQ(m.visual_min.size(), n.visual_min.size());
  EXPECT_EQ(m.population, n.fish);
  EXPECT_EQ(m.stop.max_iterations, n.stop.max_iterations);
  EXPECT_EQ(m.stop.max_evaluations, n.stop.max_evaluations);
  EXPECT_EQ(m.seed, n.seed);
}

TEST(Registry, NafsaKnobsReachNafsaOptions) {
  const Problem p = test::sphere(3);
  MethodOptions m;
  m.population = 20;
  m.stop.max_iterations = 15;
  m.seed = 9;
  m.visual = Eigen::Vector3d(4.0, 3.0, 2.0);
  m.visual_min = Eigen::Vector3d::Constant(0.01);
  m.cf_min = 0.8;
  m.cf_max = 0.95;
  m.try_number = 5;
  NafsaOptions n;
  n.fish = 20;
  n.stop = m.stop;
  n.seed = 9;
  n.visual = m.visual;
  n.visual_min = m.visual_min;
  n.cf_min = 0.8;
  n.cf_max = 0.95;
  n.try_number = 5;
  const OptimResult a = optimise(p, m), b = nafsa(p, n);
  ASSERT_EQ(a.log.size(), b.log.size());
  for (std::size_t i = 0; i < a.log.size(); ++i) {
    EXPECT_EQ(a.log[i].evaluations, b.log[i].evaluations);
    EXPECT_EQ(a.log[i].current_best, b.log[i].current_best);  // bit-identical
  }
  EXPECT_EQ(a.best_x, b.best_x);
  // each knob changes the run (it is not dropped on the way)
  auto differs = [&](auto mutate) {
    MethodOptions o = m;
    mutate(o);
    const OptimResult c = optimise(p, o);
    return c.evaluations != a.evaluations || c.best_x != a.best_x;
  };
  EXPECT_TRUE(differs([](MethodOptions& o) { o.cf_min = 0.5; }));
  EXPECT_TRUE(differs([](MethodOptions& o) { o.cf_max = 0.9; }));
  EXPECT_TRUE(differs([](MethodOptions& o) { o.try_number = 2; }));
  EXPECT_TRUE(differs([](MethodOptions& o) { o.visual_min = Eigen::Vector3d::Constant(0.5); }));
  EXPECT_TRUE(differs([](MethodOptions& o) { o.visual = Eigen::Vector3d::Constant(1.0); }));
  // and is validated under its own name
  m.cf_min = 0.0;
  test::expect_option_error([&] { optimise(p, m); }, "cf_min");
  m.cf_min = 0.8;
  m.visual_min = Eigen::Vector2d(1.0, 1.0);
  test::expect_option_error([&] { optimise(p, m); }, "visual_min");
}

}  // namespace
}  // namespace fogcal::optim
