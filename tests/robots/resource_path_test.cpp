#include "robots/resource_path.hpp"
#include "test_util.hpp"

#include <gtest/gtest.h>

namespace armsight {
namespace {

TEST(ResourcePath, RelativeAbsoluteAndFileUris) {
  EXPECT_EQ(ResolveResourceUri("meshes/a.stl", "/r/urdf"), "/r/urdf/meshes/a.stl");
  EXPECT_EQ(ResolveResourceUri("../meshes/a.stl", "/r/urdf"), "/r/meshes/a.stl");
  EXPECT_EQ(ResolveResourceUri("/abs/a.stl", "/r"), "/abs/a.stl");
  EXPECT_EQ(ResolveResourceUri("file:///abs/a.stl", "/r"), "/abs/a.stl");
}

TEST(ResourcePath, PackageAboveTheUrdfAndOnRosPackagePath) {
  test::TempDir dir;
  test::WriteText(dir / "pkg_a/package.xml", "<package/>");
  test::WriteText(dir / "ws/src/deep/pkg_b/package.xml", "<package/>");
  unsetenv("ROS_PACKAGE_PATH");
  // The URDF inside its own package.
  EXPECT_EQ(ResolveResourceUri("package://pkg_a/meshes/x.stl", dir / "pkg_a/urdf"),
            dir / "pkg_a/meshes/x.stl");
  // A sibling package next to a parent folder.
  EXPECT_EQ(ResolveResourceUri("package://pkg_a/x.stl", dir / "other/urdf"), dir / "pkg_a/x.stl");
  // Nested in a ROS_PACKAGE_PATH entry.
  setenv("ROS_PACKAGE_PATH", (dir / "ws").c_str(), 1);
  EXPECT_EQ(ResolveResourceUri("package://pkg_b/x.stl", "/"), dir / "ws/src/deep/pkg_b/x.stl");
  unsetenv("ROS_PACKAGE_PATH");
  // A folder of the right name without package.xml is not a package.
  std::filesystem::create_directories(dir / "ws2/pkg_c");
  setenv("ROS_PACKAGE_PATH", (dir / "ws2").c_str(), 1);
  EXPECT_THROW(ResolveResourceUri("package://pkg_c/x.stl", "/"), std::runtime_error);
  unsetenv("ROS_PACKAGE_PATH");
}

}  // namespace
}  // namespace armsight
