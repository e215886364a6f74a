// Extension dispatch helper.
#include "ricciquad/io/file_extension.h"

#include <gtest/gtest.h>

namespace rq {
namespace {

TEST(LowercaseExtension, LowercasesAndKeepsTheDot) {
  EXPECT_EQ(lowercase_extension("dir/Mesh.OBJ"), ".obj");
  EXPECT_EQ(lowercase_extension("a.b/mesh.ply"), ".ply");
  EXPECT_EQ(lowercase_extension("a.b/mesh"), "");
  EXPECT_EQ(lowercase_extension("mesh.tar.Gz"), ".gz");
}

}  // namespace
}  // namespace rq
