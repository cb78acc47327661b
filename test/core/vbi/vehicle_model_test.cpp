// The vehicle as a linear multibody system: reduced matrices against hand formulas, static
// wheel loads, elimination of rigid suspensions, input validation.
#include <gtest/gtest.h>

#include "core/test_fixtures.h"

#include <Eigen/Dense>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "vbi_monitor/core/vbi/vehicle_library.h"
#include "vbi_monitor/core/vbi/vehicle_model.h"

namespace vbi {
namespace {

constexpr double kG = 9.81;

double relDiff(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return (a - b).norm() / b.norm();
}

TEST(RigidBar, ReducedMassMatrixEqualsHandFormula) {
  // The paper's section 3.2 bar: M = 540 t, I = 1.38e7 kg m^2, spacing s = 17.5 m, rigid
  // suspensions. Reduced DOFs are the wheel displacements [u0, u1]; the body follows:
  //   z = (u0 + u1) / 2, theta = (u1 - u0) / s  (theta about +y: a point at x moves by
  //   z - (x - x_c) theta, wheels at x = 0 and -s, centre at -s/2).
  const double m = 540e3, inertia = 1.38e7, s = 17.5;
  for (double mw : {0.0, 1500.0}) {
    VehicleModel v = makeSuspendedRigidBar(m, inertia, mw, s, VehicleModel::kRigid, 0.0);
    ASSERT_EQ(v.numFreeBodyDofs(), 0);
    ASSERT_EQ(v.numReducedDofs(), 2);
    Eigen::Matrix2d t;
    t << 0.5, 0.5, -1.0 / s, 1.0 / s;
    const Eigen::Matrix2d expect = t.transpose() * Eigen::Vector2d(m, inertia).asDiagonal() * t +
                                   Eigen::Matrix2d::Identity() * mw;
    // The library eliminates the constraints with a complete orthogonal decomposition: exact
    // to rounding, 1e-12 relative.
    EXPECT_LT(relDiff(v.mass(), expect), 1e-12) << "mw " << mw;
    // u_full = T q: [z, theta, u0, u1] from [u0, u1].
    Eigen::MatrixXd t_full(4, 2);
    t_full << t, Eigen::Matrix2d::Identity();
    EXPECT_LT(relDiff(v.fullFromReduced(), t_full), 1e-12);
    // No stiffness left (rigid links carry no strain energy), weight split M g / 2 + mw g.
    EXPECT_LT(v.stiffness().norm(), 1e-9);
    const Eigen::Vector2d f = v.externalLoad(kG);
    EXPECT_NEAR(f[0], -(0.5 * m + mw) * kG, 1e-9 * m * kG);
    EXPECT_NEAR(f[1], -(0.5 * m + mw) * kG, 1e-9 * m * kG);
  }
  // Hand numbers: M/4 + I/s^2 = 135000 + 45061.2 on the diagonal, M/4 - I/s^2 off it.
  const VehicleModel v = makeSuspendedRigidBar(m, inertia, 0.0, s, VehicleModel::kRigid, 0.0);
  EXPECT_NEAR(v.mass()(0, 0), 180061.22, 0.01);
  EXPECT_NEAR(v.mass()(0, 1), 89938.78, 0.01);
}

TEST(RigidBar, FiniteSuspensionMatricesEqualHandFormula) {
  // Full DOFs [z, theta, u0, u1]; spring elongations e0 = z - (s/2) theta - u0,
  // e1 = z + (s/2) theta - u1; K = k (e0^T e0 + e1^T e1), C likewise, M = diag(M, I, mw, mw).
  const double m = 40e3, inertia = 2e6, mw = 1200.0, s = 12.0, k = 2e6, c = 3e4;
  const VehicleModel v = makeSuspendedRigidBar(m, inertia, mw, s, k, c);
  ASSERT_EQ(v.numFreeBodyDofs(), 2);
  Eigen::RowVector4d e0(1.0, -0.5 * s, -1.0, 0.0), e1(1.0, 0.5 * s, 0.0, -1.0);
  const Eigen::Matrix4d kk = k * (e0.transpose() * e0 + e1.transpose() * e1);
  const Eigen::Matrix4d cc = c * (e0.transpose() * e0 + e1.transpose() * e1);
  const Eigen::Vector4d md(m, inertia, mw, mw);
  // Identity transformation, matrices summed from outer products: 1e-12 relative.
  EXPECT_LT(relDiff(v.fullFromReduced(), Eigen::Matrix4d::Identity()), 1e-15);
  EXPECT_LT(relDiff(v.stiffness(), kk), 1e-12);
  EXPECT_LT(relDiff(v.damping(), cc), 1e-12);
  EXPECT_LT(relDiff(v.mass(), Eigen::Matrix4d(md.asDiagonal())), 1e-12);
  const Eigen::Vector4d f = v.externalLoad(kG);
  EXPECT_LT((f - Eigen::Vector4d(-m * kG, 0.0, -mw * kG, -mw * kG)).norm(), 1e-9 * m * kG);
}

TEST(RailwayCar, StaticWheelLoadsEqualTheWeightDistribution) {
  RailwayCarParameters p = test::passengerCar();
  const VehicleModel v = makeRailwayCar(p);
  ASSERT_EQ(v.numWheels(), 4);
  ASSERT_EQ(v.numFreeBodyDofs(), 6);  // car body, two bogies: bounce + pitch each
  ASSERT_EQ(v.numReducedDofs(), 10);
  // Wheels at 0, a, b, a + b behind the leading axle.
  const auto off = v.wheelOffsets();
  ASSERT_EQ(off.size(), 4u);
  EXPECT_DOUBLE_EQ(off[0], 0.0);
  EXPECT_DOUBLE_EQ(off[1], 2.5);
  EXPECT_DOUBLE_EQ(off[2], 17.5);
  EXPECT_DOUBLE_EQ(off[3], 20.0);
  // K q = f + L f_c with the wheels held at 0: bodies from the upper rows, wheel loads from the
  // lower ones.
  const int nu = v.numFreeBodyDofs();
  const Eigen::MatrixXd& k = v.stiffness();
  const Eigen::VectorXd f = v.externalLoad(kG);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(10);
  q.head(nu) = k.topLeftCorner(nu, nu).ldlt().solve(f.head(nu));
  const Eigen::VectorXd contact = (k * q - f).tail(4);
  const double each = (p.car_body_mass / 4 + p.bogie_mass / 2 + p.wheelset_mass) * kG;
  for (int j = 0; j < 4; ++j) {
    // Statically determinate split of a symmetric car: exact up to the solve's rounding
    // (condition of Kuu ~ 1e3): 1e-9 relative.
    EXPECT_NEAR(contact[j], each, 1e-9 * each) << "wheel " << j;
  }
  EXPECT_NEAR(contact.sum(), v.totalMass() * kG, 1e-9 * v.totalMass() * kG);
  EXPECT_NEAR(v.totalWheelLoad(kG), v.totalMass() * kG, 1e-9 * v.totalMass() * kG);
  // staticWheelLoads (the sweep's crawling axle loads) is this split.
  const Eigen::VectorXd loads = v.staticWheelLoads(kG);
  ASSERT_EQ(loads.size(), 4);
  for (int j = 0; j < 4; ++j) EXPECT_NEAR(loads[j], each, 1e-9 * each) << "wheel " << j;
  // The static sag: car body bounce = -(car/2 g / k2 + (car/2 + bogie) g / (2 k1)).
  const double sag_bogie = (p.car_body_mass / 2 + p.bogie_mass) * kG / (2 * p.primary_stiffness);
  const double sag_car = p.car_body_mass / 2 * kG / p.secondary_stiffness + sag_bogie;
  EXPECT_NEAR(q[0], -sag_car, 1e-9 * sag_car);      // car_body.bounce
  EXPECT_NEAR(q[1], 0.0, 1e-12);                    // car_body.pitch
  EXPECT_NEAR(q[2], -sag_bogie, 1e-9 * sag_bogie);  // front_bogie.bounce
}

TEST(SuspendedCar, UnevenAxlesSplitTheWeightByStatics) {
  // A rigid body on three equal springs k over wheels at 0, 3 and 10 m behind the front axle,
  // centre of mass 5 m behind it (midway between the outer axles). Spring elongations
  // e_j = z - d_j theta with d_j = x_j - x_c = 5, 2, -5. Equilibrium:
  //   k (3 z - 2 theta) = -m g,  k (-2 z + 54 theta) = 0
  //   => z = -27 m g / (79 k), theta = -m g / (79 k), wheel loads -k e_j = (22, 25, 32) m g / 79.
  const double m = 30e3, inertia = 1e6, k = 1e6;
  const VehicleModel v = makeSuspendedCar(m, inertia, 0.0, {0.0, 3.0, 10.0}, k, 0.0);
  ASSERT_EQ(v.numFreeBodyDofs(), 2);
  const Eigen::VectorXd f = v.externalLoad(kG);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(5);
  q.head(2) = v.stiffness().topLeftCorner(2, 2).ldlt().solve(f.head(2));
  const double unit = m * kG / 79.0;
  // Hand solution of a 2x2 system: rounding only, 1e-9 relative.
  EXPECT_NEAR(q[0], -27.0 * unit / k, 1e-9 * 27.0 * unit / k);
  EXPECT_NEAR(q[1], -unit / k, 1e-9 * unit / k);
  const Eigen::VectorXd contact = (v.stiffness() * q - f).tail(3);
  EXPECT_NEAR(contact[0], 22.0 * unit, 1e-9 * m * kG);
  EXPECT_NEAR(contact[1], 25.0 * unit, 1e-9 * m * kG);
  EXPECT_NEAR(contact[2], 32.0 * unit, 1e-9 * m * kG);
  const Eigen::VectorXd loads = v.staticWheelLoads(kG);
  EXPECT_NEAR(loads[0], 22.0 * unit, 1e-9 * m * kG);
  EXPECT_NEAR(loads[1], 25.0 * unit, 1e-9 * m * kG);
  EXPECT_NEAR(loads[2], 32.0 * unit, 1e-9 * m * kG);
}

TEST(SprungMass, RigidSuspensionLeavesNoFreeBodyDof) {
  const VehicleModel rigid = makeSprungMass(5750.0, 0.0, VehicleModel::kRigid, 0.0);
  EXPECT_EQ(rigid.numFreeBodyDofs(), 0);
  EXPECT_EQ(rigid.numReducedDofs(), 1);
  // The body mass lands on the wheel: a moving mass of Mv + Mw.
  EXPECT_NEAR(rigid.mass()(0, 0), 5750.0, 1e-9);
  const VehicleModel rigid_w = makeSprungMass(5750.0, 250.0, VehicleModel::kRigid, 0.0);
  EXPECT_NEAR(rigid_w.mass()(0, 0), 6000.0, 1e-9);
  EXPECT_NEAR(rigid_w.externalLoad(kG)[0], -6000.0 * kG, 1e-9);
  const VehicleModel soft = makeSprungMass(5750.0, 250.0, 1.595e6, 0.0);
  EXPECT_EQ(soft.numFreeBodyDofs(), 1);
  EXPECT_EQ(soft.numReducedDofs(), 2);
  Eigen::Matrix2d k;
  k << 1.595e6, -1.595e6, -1.595e6, 1.595e6;
  EXPECT_LT(relDiff(soft.stiffness(), k), 1e-15);
  EXPECT_EQ(makeSuspendedRigidBar(1e4, 1e5, 0.0, 5.0, VehicleModel::kRigid, 0.0).numFreeBodyDofs(),
            0);
  EXPECT_EQ(makeMovingMass(1e3).numFreeBodyDofs(), 0);
  EXPECT_EQ(makeMovingForce(1e3).numFreeBodyDofs(), 0);
}

TEST(MovingForce, IsAMasslessWheelWithAnAppliedLoad) {
  const VehicleModel f = makeMovingForce(5e4);
  EXPECT_EQ(f.numWheels(), 1);
  EXPECT_DOUBLE_EQ(f.totalMass(), 0.0);
  EXPECT_DOUBLE_EQ(f.mass()(0, 0), 0.0);
  EXPECT_NEAR(f.externalLoad(kG)[0], -5e4, 1e-9);  // gravity plays no part: no mass
  EXPECT_NEAR(f.totalWheelLoad(kG), 5e4, 1e-9);
  EXPECT_NEAR(f.staticWheelLoads(kG)[0], 5e4, 1e-9);
  EXPECT_NEAR(makeMovingMass(1e3).staticWheelLoads(kG)[0], 1e3 * kG, 1e-9);  // no free DOF
}

TEST(VehicleModel, BadInputsThrowInvalidArgument) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  // Negative or non-finite masses and inertias.
  EXPECT_THROW(makeMovingMass(-1.0), std::invalid_argument);
  EXPECT_THROW(makeMovingMass(0.0), std::invalid_argument);
  EXPECT_THROW(makeMovingForce(-10.0), std::invalid_argument);
  EXPECT_THROW(makeSprungMass(-5750.0, 0.0, 1e6, 0.0), std::invalid_argument);
  EXPECT_THROW(makeSprungMass(5750.0, -1.0, 1e6, 0.0), std::invalid_argument);
  EXPECT_THROW(makeSprungMass(5750.0, 0.0, 1e6, -1.0), std::invalid_argument);  // damping
  EXPECT_THROW(makeSprungMass(5750.0, 0.0, 0.0, 0.0), std::invalid_argument);   // stiffness
  EXPECT_THROW(makeSprungMass(5750.0, 0.0, -1e6, 0.0), std::invalid_argument);
  {
    VehicleModel v;
    EXPECT_THROW(v.addBody("b", -1.0, 0.0, 0.0), std::invalid_argument);
    EXPECT_THROW(v.addBody("b", 1.0, -1.0, 0.0), std::invalid_argument);
    EXPECT_THROW(v.addBody("b", nan, 0.0, 0.0), std::invalid_argument);
    EXPECT_THROW(v.addWheel(-1.0, 0.0), std::invalid_argument);
    EXPECT_THROW(v.addWheel(1.0, 0.5), std::invalid_argument);  // ahead of the leading axle
  }
  // Zero or inconsistent spacings.
  EXPECT_THROW(makeSuspendedRigidBar(1e4, 1e5, 0.0, 0.0, 1e6, 0.0), std::invalid_argument);
  EXPECT_THROW(makeSuspendedRigidBar(1e4, 1e5, 0.0, -3.0, 1e6, 0.0), std::invalid_argument);
  RailwayCarParameters p;
  p.car_body_mass = 4e4;
  p.car_body_pitch_inertia = 2e6;
  p.bogie_mass = 3e3;
  p.bogie_pitch_inertia = 3e3;
  p.wheelset_mass = 2e3;
  p.primary_stiffness = 1e6;
  p.secondary_stiffness = 5e5;
  p.bogie_spacing = 17.5;
  p.axle_spacing = 0.0;
  EXPECT_THROW(makeRailwayCar(p), std::invalid_argument);
  p.axle_spacing = 20.0;  // bogie spacing must exceed it
  EXPECT_THROW(makeRailwayCar(p), std::invalid_argument);
  p.axle_spacing = 2.5;
  EXPECT_NO_THROW(makeRailwayCar(p));
  EXPECT_THROW(makeSuspendedCar(4e4, 2e6, 0.0, {}, 1e6, 0.0), std::invalid_argument);
  EXPECT_THROW(makeSuspendedCar(4e4, 2e6, 0.0, {0.0, -2.0}, 1e6, 0.0), std::invalid_argument);
  // A body with no suspension (nothing restrains it).
  {
    VehicleModel v("loose");
    const int body = v.addBody("carried", 1000.0, 0.0, 0.0);
    v.addBody("loose", 500.0, 0.0, -1.0);
    const int w = v.addWheel(0.0, 0.0);
    v.addSuspensionToWheel(body, 0.0, w, 1e6, 0.0);
    EXPECT_THROW(v.finalize(), std::invalid_argument);
  }
  // A pitching body on a single suspension: its pitch is not restrained.
  {
    VehicleModel v("tippy");
    const int body = v.addBody("b", 1000.0, 500.0, -1.0);
    const int w = v.addWheel(0.0, 0.0);
    v.addSuspensionToWheel(body, 0.0, w, 1e6, 0.0);
    EXPECT_THROW(v.finalize(), std::invalid_argument);
  }
  // A vehicle without wheels.
  {
    VehicleModel v("wheelless");
    v.addBody("b", 1000.0, 0.0, 0.0);
    EXPECT_THROW(v.finalize(), std::invalid_argument);
  }
  // Suspensions naming things that do not exist.
  {
    VehicleModel v;
    const int body = v.addBody("b", 1000.0, 0.0, 0.0);
    EXPECT_THROW(v.addSuspensionToWheel(body, 0.0, 3, 1e6, 0.0), std::invalid_argument);
    EXPECT_THROW(v.addSuspensionToBody(body, 0.0, body, 0.0, 1e6, 0.0), std::invalid_argument);
  }
}

}  // namespace
}  // namespace vbi
