// Kinematics and dynamics of every shipped model against Orocos KDL on 100 random states.
#include <gtest/gtest.h>
#include <kdl/chain.hpp>
#include <kdl/chaindynparam.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainidsolver_recursive_newton_euler.hpp>
#include <kdl/chainjnttojacdotsolver.hpp>
#include <kdl/chainjnttojacsolver.hpp>

#include "sotp/models/dynamics.h"
#include "sotp/models/kinematics.h"
#include "sotp/models/registry.h"
#include "test_util.h"

namespace sotp::models {
namespace {

using testing::NearRel;

KDL::Frame ToKdl(const Transform& t) {
  return KDL::Frame(KDL::Rotation(t.R(0, 0), t.R(0, 1), t.R(0, 2), t.R(1, 0), t.R(1, 1), t.R(1, 2),
                                  t.R(2, 0), t.R(2, 1), t.R(2, 2)),
                    KDL::Vector(t.p.x(), t.p.y(), t.p.z()));
}

// One fixed segment per joint origin, then the moving segment whose tip frame is M_i, so KDL's
// "inertia about the segment tip frame" is exactly our link inertia in M_i.
KDL::Chain ToKdlChain(const RobotModel& model) {
  KDL::Chain chain;
  for (const Joint& j : model.joints()) {
    chain.addSegment(
        KDL::Segment(j.name + "_origin", KDL::Joint(KDL::Joint::None), ToKdl(j.origin)));
    const KDL::Vector axis(j.axis.x(), j.axis.y(), j.axis.z());
    const KDL::Joint joint(
        j.name, KDL::Vector::Zero(), axis,
        j.type == JointType::kRevolute ? KDL::Joint::RotAxis : KDL::Joint::TransAxis);
    const Eigen::Matrix3d& I = j.inertia.rotational;
    const KDL::RigidBodyInertia inertia(
        j.inertia.mass, KDL::Vector(j.inertia.com.x(), j.inertia.com.y(), j.inertia.com.z()),
        KDL::RotationalInertia(I(0, 0), I(1, 1), I(2, 2), I(0, 1), I(0, 2), I(1, 2)));
    chain.addSegment(KDL::Segment(j.link_name, joint, KDL::Frame::Identity(), inertia));
  }
  chain.addSegment(KDL::Segment("tool", KDL::Joint(KDL::Joint::None), ToKdl(model.tool())));
  return chain;
}

KDL::JntArray ToKdl(const Eigen::VectorXd& v) {
  KDL::JntArray a(static_cast<unsigned>(v.size()));
  a.data = v;
  return a;
}

class KdlCompare : public ::testing::TestWithParam<std::string> {};

TEST_P(KdlCompare, RandomStatesAgreeTo1e9) {
  const RobotModel full = *MakeModel(GetParam());
  const RobotModel model = full.WithoutDriveTerms();  // KDL has no friction
  const KDL::Chain chain = ToKdlChain(model);
  ASSERT_EQ(chain.getNrOfJoints(), static_cast<unsigned>(model.dof()));
  const Eigen::Vector3d& g = model.gravity();
  KDL::ChainFkSolverPos_recursive fk(chain);
  KDL::ChainJntToJacSolver jac(chain);
  KDL::ChainJntToJacDotSolver jac_dot(chain);  // hybrid: base frame, tool point (as tool_jacobian)
  KDL::ChainIdSolver_RNE id(chain, KDL::Vector(g.x(), g.y(), g.z()));
  KDL::ChainDynParam dyn(chain, KDL::Vector(g.x(), g.y(), g.z()));
  testing::RandomState rs(42);
  const int n = model.dof();
  RobotData<double> data(model);
  for (int trial = 0; trial < 100; ++trial) {
    const Eigen::VectorXd q = rs.Q(model), qd = rs.Uniform(n, 2.0), qdd = rs.Uniform(n, 5.0);
    SCOPED_TRACE("trial " + std::to_string(trial));
    KDL::Frame f;
    ASSERT_GE(fk.JntToCart(ToKdl(q), f), 0);
    const Pose<double> pose = tool_pose(model, data, q);
    Eigen::Vector3d kp(f.p.x(), f.p.y(), f.p.z());
    Eigen::Matrix3d kR;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) kR(r, c) = f.M(r, c);
    EXPECT_TRUE(NearRel(pose.p, kp, 1e-9));
    EXPECT_TRUE(NearRel(pose.R, kR, 1e-9));

    KDL::Jacobian kj(n);
    ASSERT_GE(jac.JntToJac(ToKdl(q), kj), 0);
    EXPECT_TRUE(NearRel(tool_jacobian(model, q), kj.data, 1e-9));

    // Tool acceleration J_p qdd + (dJ_p/dt) qd.
    KDL::Twist jdot_qd;
    ASSERT_GE(jac_dot.JntToJacDot(KDL::JntArrayVel(ToKdl(q), ToKdl(qd)), jdot_qd), 0);
    const Eigen::Vector3d ka = kj.data.topRows<3>() * qdd +
                               Eigen::Vector3d(jdot_qd.vel.x(), jdot_qd.vel.y(), jdot_qd.vel.z());
    EXPECT_TRUE(NearRel(tool_acceleration(model, q, qd, qdd), ka, 1e-9));

    KDL::JntArray tau(n);
    KDL::Wrenches ext(chain.getNrOfSegments(), KDL::Wrench::Zero());
    ASSERT_GE(id.CartToJnt(ToKdl(q), ToKdl(qd), ToKdl(qdd), ext, tau), 0);
    EXPECT_TRUE(NearRel(inverse_dynamics(model, q, qd, qdd), tau.data, 1e-9));

    KDL::JntSpaceInertiaMatrix M(n);
    ASSERT_GE(dyn.JntToMass(ToKdl(q), M), 0);
    EXPECT_TRUE(NearRel(mass_matrix(model, q), M.data, 1e-9));

    KDL::JntArray grav(n), cor(n);
    ASSERT_GE(dyn.JntToGravity(ToKdl(q), grav), 0);
    EXPECT_TRUE(NearRel(gravity_torques(model, q), grav.data, 1e-9));
    ASSERT_GE(dyn.JntToCoriolis(ToKdl(q), ToKdl(qd), cor), 0);
    EXPECT_TRUE(NearRel(coriolis_torques(model, q, qd), cor.data, 1e-9));
  }
}

INSTANTIATE_TEST_SUITE_P(Shipped, KdlCompare, ::testing::ValuesIn(testing::ShippedModels()));

}  // namespace
}  // namespace sotp::models
