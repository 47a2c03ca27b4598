// The contact filter only spares the narrow phase work: on random poses of every pair of
// primitive shapes it never discards a pair that MuJoCo finds touching, and a whole
// demonstration with it is the same, bit for bit, as without it.
#include <gtest/gtest.h>

#include <mujoco/mujoco.h>

#include <array>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>

#include "turner/dataset/episode_file.hpp"
#include "turner/sil/contact_filter.hpp"
#include "turner/sil/demonstration.hpp"
#include "turner/sil/demonstration_set.hpp"
#include "turner/sil/mjcf.hpp"

namespace {

namespace fs = std::filesystem;
using namespace turner::sil;

// The world's shapes at the world's scale: a pancake's edge capsule, a blade, a rim, spheres.
constexpr std::array<const char*, 5> kShapes = {
    R"(type="box" size="0.06 0.02 0.0005")", R"(type="capsule" size="0.0025 0.03")", R"(type="sphere" size="0.01")",
    R"(type="cylinder" size="0.02 0.006")", R"(type="ellipsoid" size="0.03 0.02 0.008")"};

// Two free bodies of the given shapes over a plane, the second with a contact margin.
std::string pair_model(const char* a, const char* b, double margin) {
  return std::string(R"(<mujoco><option><flag multiccd="enable"/></option><worldbody>
    <geom type="plane" size="1 1 0.01"/>
    <body><freejoint/><geom )") +
         a + R"(/></body>
    <body><freejoint/><geom )" +
         b + " margin=\"" + std::to_string(margin) + R"("/></body>
  </worldbody></mujoco>)";
}

struct Contacts {
  int count = 0;
  std::string bytes;  // every field of every contact, to compare exactly
};

Contacts collide(const mjModel* m, mjData* d) {
  mj_forward(m, d);
  Contacts c;
  c.count = d->ncon;
  c.bytes.assign(reinterpret_cast<const char*>(d->contact), sizeof(mjContact) * static_cast<std::size_t>(d->ncon));
  return c;
}

void random_pose(mjData* d, int body, std::mt19937& rng) {
  std::uniform_real_distribution<double> near(-0.05, 0.05), unit(-1.0, 1.0);
  double* q = d->qpos + 7 * body;
  q[0] = near(rng);
  q[1] = near(rng);
  q[2] = 0.04 + near(rng);  // some poses reach into the plane
  double n = 0.0;
  for (int k = 3; k < 7; ++k) {
    q[k] = unit(rng);
    n += q[k] * q[k];
  }
  for (int k = 3; k < 7; ++k) q[k] /= std::sqrt(n);
}

TEST(ContactFilter, NeverDiscardsAPairTheNarrowPhaseFindsTouching) {
  install_contact_filter();
  const mjfConFilt filter = mjcb_contactfilter;
  ASSERT_NE(filter, nullptr);
  std::mt19937 rng(7);
  int touching = 0, discarded_apart = 0, apart = 0;
  for (const char* a : kShapes) {
    for (const char* b : kShapes) {
      for (const double margin : {0.0, 0.004}) {
        mjModel* m = load_mjcf(pair_model(a, b, margin));
        ASSERT_NE(m, nullptr);
        mjData* d = mj_makeData(m);
        for (int trial = 0; trial < 300; ++trial) {
          random_pose(d, 0, rng);
          random_pose(d, 1, rng);
          // mj_forward normalises the quaternions in place: both calls start from one pose.
          std::array<double, 14> pose{};
          std::memcpy(pose.data(), d->qpos, sizeof(pose));
          mjcb_contactfilter = nullptr;
          const Contacts unfiltered = collide(m, d);
          // The pair of the two shapes, outside MuJoCo's call: geom 0 is the plane.
          const bool verdict = cannot_touch(m, d, 1, 2);
          mjcb_contactfilter = filter;
          std::memcpy(d->qpos, pose.data(), sizeof(pose));
          const Contacts filtered = collide(m, d);
          ASSERT_EQ(filtered.count, unfiltered.count)
              << a << " / " << b << ", margin " << margin << ", trial " << trial;
          ASSERT_EQ(filtered.bytes, unfiltered.bytes) << a << " / " << b << ", trial " << trial;
          bool pair_touches = false;
          for (int c = 0; c < d->ncon; ++c)
            pair_touches = pair_touches || (d->contact[c].geom1 != 0 && d->contact[c].geom2 != 0);
          touching += pair_touches ? 1 : 0;
          EXPECT_FALSE(pair_touches && verdict) << a << " / " << b << ", trial " << trial;
          if (!pair_touches) {
            ++apart;
            discarded_apart += verdict ? 1 : 0;
          }
        }
        mj_deleteData(d);
        mj_deleteModel(m);
      }
    }
  }
  // The poses cover both cases, and the filter does spare the narrow phase most pairs
  // that are apart.
  EXPECT_GT(touching, 1000);
  EXPECT_GT(discarded_apart, apart / 2) << discarded_apart << " of " << apart;
}

TEST(ContactFilter, KeepsMujocosOwnRulesForPairsOfOneBodyAndOfExcludedTypes) {
  mjModel* m = load_mjcf(R"(<mujoco><worldbody>
    <body><freejoint/><geom type="sphere" size="0.02"/><geom type="sphere" size="0.02" pos="0.01 0 0"/>
      <body pos="0 0 0.03"><joint type="hinge"/><geom type="sphere" size="0.02"/></body></body>
    <body pos="0.01 0 0"><freejoint/><geom type="sphere" size="0.02" contype="2" conaffinity="2"/></body>
  </worldbody></mujoco>)");
  ASSERT_NE(m, nullptr);
  mjData* d = mj_makeData(m);
  mj_forward(m, d);
  EXPECT_TRUE(cannot_touch(m, d, 0, 1)) << "one body";
  EXPECT_TRUE(cannot_touch(m, d, 0, 2)) << "a body and its child";
  EXPECT_TRUE(cannot_touch(m, d, 0, 3)) << "contype/conaffinity";
  m->opt.disableflags |= mjDSBL_FILTERPARENT;
  EXPECT_FALSE(cannot_touch(m, d, 0, 2)) << "parent filtering disabled";
  mj_deleteData(d);
  mj_deleteModel(m);
}

std::string contents(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(ContactFilter, ADemonstrationIsTheSameBitForBitWithAndWithoutIt) {
  // A fast put of the heavy pancake: scooping, carrying and a hard landing on the tray.
  DemonstrationCondition c = paper_demonstration_set().front();
  for (const DemonstrationCondition& k : paper_demonstration_set()) {
    if (k.position == GridPosition::lower_right && k.commanded_T_s == 4.0 && k.object.mass_kg == 0.09 && k.trial == 1)
      c = k;
  }
  const DemonstrationSpec spec = to_spec(c, 1);
  const fs::path dir = fs::temp_directory_path() / "turner_contact_filter_test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  {
    SilSession session(c.object, false);
    ASSERT_NE(mjcb_contactfilter, nullptr) << "the world installs the filter";
    const turner::dataset::Episode e = session.demonstrate(spec).episode;
    EXPECT_TRUE(e.success);
    write_episode(e, dir / "filtered.h5");
  }
  const mjfConFilt filter = mjcb_contactfilter;
  mjcb_contactfilter = nullptr;
  {
    SilSession session(c.object, false);
    write_episode(session.demonstrate(spec).episode, dir / "unfiltered.h5");
  }
  mjcb_contactfilter = filter;
  EXPECT_EQ(contents(dir / "filtered.h5"), contents(dir / "unfiltered.h5"));
  fs::remove_all(dir);
}

}  // namespace
