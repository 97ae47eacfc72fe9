#include "robots/kinematics.hpp"
#include "robots/mesh_io.hpp"
#include "robots/primitives.hpp"
#include "robots/robot_checks.hpp"
#include "robots/urdf_loader.hpp"
#include "test_util.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

namespace armsight {
namespace {
namespace fs = std::filesystem;
using test::TempDir;

std::string ErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) { return e.what(); }
  return "(no exception)";
}

TEST(UrdfLoader, BundledIrb120HasRosIndustrialNamesLimitsAndMass) {
  const RobotModel r = LoadRobot(test::BundledRobot());
  EXPECT_EQ(r.name, "abb_irb120_3_58");
  ASSERT_EQ(r.dof(), 6);
  const double d = M_PI / 180;
  const double lower[] = {-165, -110, -110, -160, -120, -400};
  const double upper[] = {165, 110, 70, 160, 120, 400};
  const double speed[] = {250, 250, 250, 320, 320, 420};
  for (int i = 0; i < 6; ++i) {
    const Joint& j = r.joints[r.q_joints[i]];
    EXPECT_EQ(j.name, "joint_" + std::to_string(i + 1));
    EXPECT_EQ(r.links[j.child_link].name, "link_" + std::to_string(i + 1));
    EXPECT_NEAR(j.lower, lower[i] * d, 1e-12);
    EXPECT_NEAR(j.upper, upper[i] * d, 1e-12);
    EXPECT_NEAR(j.max_velocity, speed[i] * d, 1e-12);
    EXPECT_GT(j.max_effort, 0);
  }
  for (const char* name : {"base_link", "flange", "tool0"}) EXPECT_GE(r.FindLink(name), 0) << name;
  EXPECT_NEAR(r.TotalMass(), 25.0, 0.05);
  for (const auto& l : r.links) {
    if (l.visual.empty()) continue;
    EXPECT_GT(l.inertial.mass, 0) << l.name;
    // Physical inertia: positive definite and the triangle inequality on principal moments.
    const Eigen::Vector3d m =
        Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(l.inertial.inertia).eigenvalues();
    EXPECT_GT(m.minCoeff(), 0) << l.name;
    EXPECT_LE(m.maxCoeff(), m.sum() - m.maxCoeff() + 1e-12) << l.name;
    // The centre of mass lies inside the link's geometry.
    EXPECT_TRUE(Bounds(l.visual).contains(l.inertial.com)) << l.name;
  }
}

TEST(UrdfLoader, ThirdPartyPackageWithMillimetreStlMeshes) {
  TempDir dir;
  // Copy the fixture package and write its STL meshes in millimetres (scale 0.001 in the URDF).
  const fs::path pkg = dir.path() / "src" / "abb_irb120_support";
  fs::create_directories(pkg / "urdf");
  fs::copy(test::SourceDir() + "/tests/data/abb_irb120_support/package.xml", pkg / "package.xml");
  fs::copy(test::ThirdPartyUrdf(), pkg / "urdf" / "irb120_3_58.urdf");
  const Mesh box_mm = MakeBox({100, 60, 40});  // 0.1 x 0.06 x 0.04 m once scaled
  for (const char* kind : {"visual", "collision"}) {
    fs::create_directories(pkg / "meshes/irb120_3_58" / kind);
    for (const char* link :
         {"base_link", "link_1", "link_2", "link_3", "link_4", "link_5", "link_6"}) {
      WriteStl(box_mm, (pkg / "meshes/irb120_3_58" / kind / (std::string(link) + ".stl")).string());
    }
  }
  // Found above the URDF (no ROS_PACKAGE_PATH), pointing at the folder as a user would.
  unsetenv("ROS_PACKAGE_PATH");
  const RobotModel r = LoadRobot(pkg.string());
  ASSERT_EQ(r.dof(), 6);
  const Link& base = r.links[r.LinkIndex("base_link")];
  EXPECT_EQ(base.visual.triangles.size(), 12u);
  EXPECT_LT((Bounds(base.visual).sizes() - Eigen::Vector3d(0.1, 0.06, 0.04)).norm(), 1e-6);
  EXPECT_EQ(base.mesh_files.front(), (pkg / "meshes/irb120_3_58/visual/base_link.stl").string());
  const LinkPoses T = ForwardKinematics(r, Eigen::VectorXd::Zero(6));
  EXPECT_LT((T[r.LinkIndex("tool0")].translation() - Eigen::Vector3d(0.374, 0, 0.63)).norm(),
            1e-12);
}

TEST(UrdfLoader, PackageFoundOnRosPackagePath) {
  TempDir dir;
  test::WriteText(dir / "ws/src/my_meshes/package.xml",
                  "<package><name>my_meshes</name></package>");
  fs::create_directories(dir / "ws/src/my_meshes/m");
  WriteStl(MakeBox({1, 1, 1}), dir / "ws/src/my_meshes/m/box.stl");
  test::WriteText(dir / "robot/r.urdf", R"(<robot name="r"><link name="a"><visual><geometry>
      <mesh filename="package://my_meshes/m/box.stl" scale="0.5 2 1"/></geometry></visual></link></robot>)");
  setenv("ROS_PACKAGE_PATH", (dir / "elsewhere:" + dir / "ws").c_str(), 1);
  const RobotModel r = LoadRobot(dir / "robot/r.urdf");
  unsetenv("ROS_PACKAGE_PATH");
  EXPECT_LT((Bounds(r.links[0].visual).sizes() - Eigen::Vector3d(0.5, 2, 1)).norm(), 1e-6);
}

TEST(UrdfLoader, PrimitivesAndVisualOrigins) {
  const RobotModel r = ParseUrdf(R"(<robot name="p"><link name="a">
      <visual><origin xyz="1 0 0" rpy="0 0 1.5707963267948966"/><geometry><box size="0.2 0.1 0.4"/></geometry></visual>
      <visual><geometry><sphere radius="0.05"/></geometry></visual>
      <collision><geometry><cylinder radius="0.1" length="0.3"/></geometry></collision>
      </link></robot>)",
                                 "p.urdf");
  const Mesh& v = r.links[0].visual;
  const Eigen::AlignedBox3d b = Bounds(v);
  EXPECT_NEAR(b.max().x(), 1.05, 1e-9);  // box rotated 90° about z: 0.1 wide along x
  EXPECT_NEAR(b.max().y(), 0.1, 1e-9);
  EXPECT_NEAR(b.max().z(), 0.2, 1e-9);
  EXPECT_NEAR(Bounds(r.links[0].collision).max().z(), 0.15, 1e-9);
}

TEST(UrdfLoader, MalformedXmlNamesFileAndLine) {
  TempDir dir;
  test::WriteText(dir / "bad.urdf",
                  "<robot name=\"x\">\n  <link name=\"a\">\n  </lnk>\n</robot>\n");
  const std::string e = ErrorOf([&] { LoadRobot(dir / "bad.urdf"); });
  EXPECT_EQ(e.rfind((dir / "bad.urdf") + ":3: malformed XML", 0), 0u) << e;
}

TEST(UrdfLoader, UnknownJointTypeNamesJointAndLine) {
  const std::string e = ErrorOf([] {
    ParseUrdf(
        "<robot name=\"x\">\n<link name=\"a\"/><link name=\"b\"/>\n"
        "<joint name=\"j\" type=\"wobbly\"><parent link=\"a\"/><child "
        "link=\"b\"/></joint>\n</robot>",
        "x.urdf");
  });
  EXPECT_EQ(e,
            "x.urdf:3: joint 'j': unknown joint type 'wobbly'; expected revolute, continuous, "
            "prismatic or fixed");
  const std::string f = ErrorOf([] {
    ParseUrdf(
        "<robot name=\"x\"><link name=\"a\"/><link name=\"b\"/>\n"
        "<joint name=\"free\" type=\"floating\"><parent link=\"a\"/><child "
        "link=\"b\"/></joint></robot>",
        "x.urdf");
  });
  EXPECT_EQ(f,
            "x.urdf:2: joint 'free': unsupported joint type 'floating' (armsight supports "
            "revolute, continuous, prismatic, fixed)");
  const std::string g = ErrorOf([] {
    ParseUrdf(
        "<robot name=\"x\"><link name=\"a\"/><link name=\"b\"/>\n"
        "<joint name=\"r\" type=\"revolute\"><parent link=\"a\"/><child "
        "link=\"b\"/></joint></robot>",
        "x.urdf");
  });
  EXPECT_EQ(g, "x.urdf:2: joint 'r' (revolute) has no <limit> element");
}

TEST(UrdfLoader, MissingMeshNamesLinkElementAndPath) {
  TempDir dir;
  test::WriteText(dir / "r.urdf",
                  "<robot name=\"r\">\n  <link name=\"arm\">\n    <visual>\n      <geometry>\n"
                  "        <mesh filename=\"meshes/arm.stl\"/>\n      </geometry>\n    </visual>\n "
                  " </link>\n</robot>\n");
  const std::string e = ErrorOf([&] { LoadRobot(dir / "r.urdf"); });
  EXPECT_EQ(e, (dir / "r.urdf") +
                   ":5: link 'arm' <visual>: mesh file not found: 'meshes/arm.stl' (looked at " +
                   (dir / "meshes/arm.stl") + ")");
  // Kinematics alone does not need the meshes.
  UrdfLoadOptions o;
  o.load_geometry = false;
  EXPECT_NO_THROW(LoadRobot(dir / "r.urdf", o));
}

TEST(UrdfLoader, UnresolvablePackageIsNamed) {
  unsetenv("ROS_PACKAGE_PATH");
  const std::string e = ErrorOf([] {
    ParseUrdf(
        "<robot name=\"r\"><link name=\"a\"><visual><geometry>\n<mesh "
        "filename=\"package://nowhere/x.stl\"/>"
        "</geometry></visual></link></robot>",
        "/tmp/r.urdf");
  });
  EXPECT_EQ(e,
            "/tmp/r.urdf:2: link 'a' <visual>: cannot resolve 'package://nowhere/x.stl': no folder "
            "'nowhere' "
            "with a package.xml on ROS_PACKAGE_PATH or above /tmp");
}

TEST(UrdfLoader, RobotFolderWithoutOrWithSeveralUrdfs) {
  TempDir dir;
  fs::create_directories(dir / "empty");
  EXPECT_EQ(ErrorOf([&] { LoadRobot(dir / "empty"); }),
            "no URDF (*.urdf) in robot folder " + (dir / "empty") + " (nor in its urdf/)");
  test::WriteText(dir / "two/a.urdf", "<robot name=\"a\"><link name=\"l\"/></robot>");
  test::WriteText(dir / "two/b.urdf", "<robot name=\"b\"><link name=\"l\"/></robot>");
  EXPECT_EQ(ErrorOf([&] { LoadRobot(dir / "two"); }),
            "robot folder " + (dir / "two") + " holds several URDFs; pass one:\n  " +
                (dir / "two/a.urdf") + "\n  " + (dir / "two/b.urdf"));
  EXPECT_EQ(ErrorOf([&] { LoadRobot(dir / "nothing_here"); }),
            "robot path not found: " + (dir / "nothing_here"));
}

TEST(UrdfLoader, UrdfdomErrorsEndUpInTheMessage) {
  // A joint whose child link does not exist: urdfdom rejects it; its reason must be in the message.
  const std::string e = ErrorOf([] {
    ParseUrdf(
        "<robot name=\"x\"><link name=\"a\"/>"
        "<joint name=\"j\" type=\"fixed\"><parent link=\"a\"/><child "
        "link=\"ghost\"/></joint></robot>",
        "x.urdf");
  });
  EXPECT_EQ(e.rfind("x.urdf: urdfdom cannot parse the URDF: ", 0), 0u) << e;
  EXPECT_NE(e.find("ghost"), std::string::npos) << e;
}

TEST(UrdfLoader, JointsThatDoNotFormATreeAreNamed) {
  // urdfdom links the links of a loop to each other by shared pointers and leaks them
  // (found by fuzz/ urdf), so these are refused before it reads the file.
  const auto error = [](const std::string& joints) {
    return ErrorOf([&] {
      ParseUrdf("<robot name=\"x\"><link name=\"a\"/><link name=\"b\"/><link name=\"c\"/>\n" +
                    joints + "</robot>",
                "x.urdf");
    });
  };
  const auto joint = [](const std::string& name, const std::string& parent,
                        const std::string& child) {
    return "<joint name=\"" + name + "\" type=\"fixed\"><parent link=\"" + parent +
           "\"/><child link=\"" + child + "\"/></joint>\n";
  };
  EXPECT_EQ(error(joint("j", "b", "b")),
            "x.urdf:2: joint 'j' has link 'b' as both parent and child");
  EXPECT_EQ(error(joint("j1", "a", "b") + joint("j2", "b", "c") + joint("j3", "c", "b")),
            "x.urdf:4: joint 'j3': link 'b' is already the child of joint 'j1'");
  EXPECT_EQ(error(joint("j1", "a", "b") + joint("j2", "b", "c") + joint("j3", "c", "a")),
            "x.urdf:4: the joints form a loop: a -> b -> c -> a");
  EXPECT_EQ(error("<joint name=\"j\" type=\"fixed\"><child link=\"b\"/></joint>"),
            "x.urdf:2: joint 'j' has no <parent link=\"...\"/>");
  EXPECT_EQ(error(joint("j1", "a", "b") + joint("j2", "b", "c")).rfind("x.urdf: urdfdom", 0),
            std::string::npos);
}

TEST(UrdfLoader, TextThatIsNotUtf8OrHoldsControlCharactersIsNamed) {
  // tinyxml 2.6 trusts a UTF-8 lead byte's length and reads past the end of the text (fuzz/ urdf).
  EXPECT_EQ(
      ErrorOf([] { ParseUrdf("<robot name=\"x\">\n<link name=\"\xea\"/></robot>", "x.urdf"); }),
      "x.urdf:2: byte 0xea is not UTF-8 (armsight reads XML as UTF-8)");
  EXPECT_EQ(
      ErrorOf([] { ParseUrdf("<robot name=\"x\">\x11<link name=\"a\"/></robot>", "x.urdf"); }),
      "x.urdf:1: control character 0x11 (XML does not allow it)");
  // Well-formed UTF-8 (a name in Greek, a comment with a CJK character) is read.
  EXPECT_EQ(ParseUrdf("<robot name=\"\xce\xb1\"><!-- \xe6\xa9\x9f --><link name=\"a\"/></robot>",
                      "x.urdf")
                .name,
            "\xce\xb1");
}

// A two-link robot with one revolute joint; `visual` is base_link's <visual> content and
// `inertial` l1's <inertial> content (line 2 and 3 of the text).
const char* const kInertia =
    "<inertia ixx=\"1\" ixy=\"0\" ixz=\"0\" iyy=\"1\" iyz=\"0\" izz=\"1\"/>";

std::string OneJointUrdf(const std::string& visual,
                         const std::string& inertial = std::string("<mass value=\"1\"/>") +
                                                       kInertia) {
  return "<robot name=\"r\">\n"
         "  <link name=\"base_link\"><visual>" +
         visual +
         "</visual></link>\n"
         "  <link name=\"l1\"><inertial>" +
         inertial +
         "</inertial></link>\n"
         "  <joint name=\"j1\" type=\"revolute\"><parent link=\"base_link\"/><child link=\"l1\"/>"
         "<axis xyz=\"0 0 1\"/><limit lower=\"-1\" upper=\"1\" effort=\"1\" "
         "velocity=\"1\"/></joint>\n"
         "</robot>\n";
}

TEST(UrdfLoader, RobotWithoutMovableJointsIsNotTrackable) {
  const RobotModel none =
      ParseUrdf("<robot name=\"r\"><link name=\"base_link\"/></robot>", "r.urdf");
  const std::string expected =
      "URDF r.urdf: robot 'r' has no movable joints; armsight needs a chain of revolute, "
      "continuous or "
      "prismatic joints to track or pose a robot";
  EXPECT_EQ(ErrorOf([&] { CheckTrackable(none); }), expected);
  const RobotModel fixed = ParseUrdf(
      "<robot name=\"r\"><link name=\"base_link\"/><link name=\"tool0\"/>"
      "<joint name=\"j\" type=\"fixed\"><parent link=\"base_link\"/>"
      "<child link=\"tool0\"/></joint></robot>",
      "r.urdf");
  EXPECT_EQ(ErrorOf([&] { CheckTrackable(fixed); }), expected);
  EXPECT_NO_THROW(CheckTrackable(
      ParseUrdf(OneJointUrdf("<geometry><box size=\"1 1 1\"/></geometry>"), "r.urdf")));
}

TEST(UrdfLoader, NonFiniteNumbersNameLinkElementAndAttribute) {
  // urdfdom logs "not a float" and drops the element (the link loses its mass or geometry):
  // armsight refuses instead, naming the line, link, element and attribute.
  const auto error = [](const std::string& urdf) {
    return ErrorOf([&] { ParseUrdf(urdf, "r.urdf"); });
  };
  EXPECT_EQ(
      error(OneJointUrdf("<geometry><box size=\"1 1 1\"/></geometry>", "<mass value=\"nan\"/>")),
      "r.urdf:3: link 'l1' <inertial> <mass value=\"nan\">: expected finite numbers, got nan");
  EXPECT_EQ(error(OneJointUrdf("<geometry><box size=\"nan 0.1 0.1\"/></geometry>")),
            "r.urdf:2: link 'base_link' <visual> <box size=\"nan 0.1 0.1\">: expected finite "
            "numbers, got nan");
  EXPECT_EQ(error(OneJointUrdf("<geometry><cylinder radius=\"inf\" length=\"1\"/></geometry>")),
            "r.urdf:2: link 'base_link' <visual> <cylinder radius=\"inf\">: expected finite "
            "numbers, got inf");
  EXPECT_EQ(
      error(OneJointUrdf("<origin xyz=\"nan 0 0\"/><geometry><box size=\"1 1 1\"/></geometry>")),
      "r.urdf:2: link 'base_link' <visual> <origin xyz=\"nan 0 0\">: expected finite numbers, got "
      "nan");
  EXPECT_EQ(
      error(OneJointUrdf("<origin rpy=\"0 x 0\"/><geometry><box size=\"1 1 1\"/></geometry>")),
      "r.urdf:2: link 'base_link' <visual> <origin rpy=\"0 x 0\">: 'x' is not a number");
  EXPECT_EQ(error(OneJointUrdf("<geometry><mesh filename=\"m.stl\" scale=\"1 1\"/></geometry>")),
            "r.urdf:2: link 'base_link' <visual> <mesh scale=\"1 1\">: expected 3 numbers, got 2");
  EXPECT_EQ(
      error(OneJointUrdf("<geometry><box size=\"1 1 1\"/></geometry>",
                         "<mass value=\"1\"/><inertia ixx=\"nan\" ixy=\"0\" ixz=\"0\" iyy=\"1\" "
                         "iyz=\"0\" izz=\"1\"/>")),
      "r.urdf:3: link 'l1' <inertial> <inertia ixx=\"nan\">: expected finite numbers, got nan");
  std::string joint = OneJointUrdf("<geometry><box size=\"1 1 1\"/></geometry>");
  joint.replace(joint.find("upper=\"1\""), 9, "upper=\"nan\"");
  EXPECT_EQ(error(joint),
            "r.urdf:4: joint 'j1' <limit upper=\"nan\">: expected finite numbers, got nan");
}

TEST(UrdfLoader, NonPositiveSizesAndZeroScaleNameLinkAndElement) {
  const auto error = [](const std::string& urdf) {
    return ErrorOf([&] { ParseUrdf(urdf, "r.urdf"); });
  };
  EXPECT_EQ(error(OneJointUrdf("<geometry><box size=\"0.1 -1 0.1\"/></geometry>")),
            "r.urdf:2: link 'base_link' <visual> <box size>: expected positive finite values, got "
            "0.1 -1 0.1");
  EXPECT_EQ(error(OneJointUrdf("<geometry><box size=\"0 0.1 0.1\"/></geometry>")),
            "r.urdf:2: link 'base_link' <visual> <box size>: expected positive finite values, got "
            "0 0.1 0.1");
  EXPECT_EQ(error(OneJointUrdf("<geometry><cylinder radius=\"0\" length=\"1\"/></geometry>")),
            "r.urdf:2: link 'base_link' <visual> <cylinder radius>: expected positive finite "
            "values, got 0");
  EXPECT_EQ(error(OneJointUrdf("<geometry><sphere radius=\"-0.1\"/></geometry>")),
            "r.urdf:2: link 'base_link' <visual> <sphere radius>: expected positive finite values, "
            "got -0.1");
  EXPECT_EQ(error(OneJointUrdf("<geometry><box size=\"1 1 1\"/></geometry>",
                               std::string("<mass value=\"-2\"/>") + kInertia)),
            "r.urdf:3: link 'l1' <inertial> <mass value>: expected a finite mass >= 0 kg, got -2");
  TempDir dir;
  WriteStl(MakeBox({1, 1, 1}), dir / "m.stl");
  test::WriteText(dir / "r.urdf",
                  OneJointUrdf("<geometry><mesh filename=\"m.stl\" scale=\"1 0 1\"/></geometry>"));
  EXPECT_EQ(ErrorOf([&] { LoadRobot(dir / "r.urdf"); }),
            (dir / "r.urdf") +
                ":2: link 'base_link' <visual> <mesh scale>: expected finite non-zero factors, got "
                "1 0 1");
  // A negative scale mirrors: allowed, and the triangles stay outward.
  test::WriteText(dir / "r.urdf",
                  OneJointUrdf("<geometry><mesh filename=\"m.stl\" scale=\"-1 1 1\"/></geometry>"));
  EXPECT_GT(SignedVolume(LoadRobot(dir / "r.urdf").links[0].visual), 0.99);
}

TEST(UrdfLoader, BadMeshFilesNameTheUrdfLineAndTheMesh) {
  TempDir dir;
  const std::string urdf = OneJointUrdf("<geometry><mesh filename=\"m.stl\"/></geometry>");
  test::WriteText(dir / "r.urdf", urdf);
  const auto error = [&] { return ErrorOf([&] { LoadRobot(dir / "r.urdf"); }); };
  const std::string at = (dir / "r.urdf") + ":2: link 'base_link' <visual>: ";
  EXPECT_EQ(error(), at + "mesh file not found: 'm.stl' (looked at " + (dir / "m.stl") + ")");
  test::WriteText(dir / "m.stl", "");
  EXPECT_EQ(error(), at + "cannot read mesh " + (dir / "m.stl") + ": File is empty");
  test::WriteText(dir / "m.stl",
                  "solid x\nfacet normal 0 0 1\nouter loop\nvertex nan 0 0\nvertex 1 0 0\n"
                  "vertex 0 1 0\nendloop\nendfacet\nendsolid x\n");
  EXPECT_EQ(error(), at + "mesh " + (dir / "m.stl") + ": vertex 0 is not finite (nan 0 0)");
}

}  // namespace
}  // namespace armsight
