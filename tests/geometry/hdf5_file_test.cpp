#include "hdf5_file.h"

#include <gtest/gtest.h>

#include "auvnet/geometry/error.h"
#include "message_of.h"
#include "test_meshes.h"

namespace hdf5 = auvnet::geometry::hdf5;
using auvnet::test::ScratchDir;

// The layer's contract: callers hold hdf5_lock() around every use of HDF5.
TEST(Hdf5File, StringAttributesRoundTripAtAFixedLength) {
  ScratchDir dir;
  std::lock_guard lock(hdf5::hdf5_lock());
  {
    auto file = hdf5::File::create(dir / "a.hdf5");
    file.set_attribute("empty", std::string());
    file.set_attribute("text", std::string("{\"points\": 500, \"name\": \"Zoë\"}"));
    file.close();
  }
  const hid_t id = H5Fopen((dir / "a.hdf5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  const hid_t attribute = H5Aopen(id, "text", H5P_DEFAULT);
  const hid_t type = H5Aget_type(attribute);
  EXPECT_EQ(H5Tis_variable_str(type), 0);  // nothing in the global heap
  H5Tclose(type), H5Aclose(attribute), H5Fclose(id);
  const auto file = hdf5::File::open(dir / "a.hdf5");
  EXPECT_EQ(file.string_attribute("empty"), "");
  EXPECT_EQ(file.string_attribute("text"), "{\"points\": 500, \"name\": \"Zoë\"}");
}

TEST(Hdf5File, VariableLengthStringsOfEarlierFilesStillRead) {
  ScratchDir dir;
  std::lock_guard lock(hdf5::hdf5_lock());
  {  // as the library wrote them before fixed-length strings
    const hid_t id = H5Fcreate((dir / "old.hdf5").c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    const hid_t type = H5Tcopy(H5T_C_S1);
    H5Tset_size(type, H5T_VARIABLE);
    H5Tset_cset(type, H5T_CSET_UTF8);
    const hid_t space = H5Screate(H5S_SCALAR);
    const hid_t attribute = H5Acreate2(id, "name", type, space, H5P_DEFAULT, H5P_DEFAULT);
    const char* text = "an old car";
    ASSERT_GE(H5Awrite(attribute, type, &text), 0);
    H5Aclose(attribute), H5Sclose(space), H5Tclose(type), H5Fclose(id);
  }
  EXPECT_EQ(hdf5::File::open(dir / "old.hdf5").string_attribute("name"), "an old car");
}

TEST(Hdf5File, ANumberReadAsAStringIsAnErrorNamingTheFile) {
  ScratchDir dir;
  std::lock_guard lock(hdf5::hdf5_lock());
  {
    auto file = hdf5::File::create(dir / "n.hdf5");
    file.set_attribute("count", 3L);
    file.close();
  }
  const auto file = hdf5::File::open(dir / "n.hdf5");
  const std::string message = auvnet::test::message_of<auvnet::geometry::GeometryError>(
      [&] { file.string_attribute("count"); });
  EXPECT_NE(message.find("n.hdf5"), std::string::npos) << message;
  EXPECT_NE(message.find("'count' is not one string"), std::string::npos) << message;
}
