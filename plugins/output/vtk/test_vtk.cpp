// Unit tests of the vtk writer: the .vtp/.vti files are well-formed XML with
// every array of the right type, component count and length; decoded binary
// and parsed ascii values equal the stores' values exactly; the shape tensor
// and axis a match known rotations; the .pvd collections list every frame,
// also continued after a restart.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <sstream>

#include <boost/property_tree/ptree.hpp>
#include <boost/property_tree/xml_parser.hpp>

#include "output_common/base64.hpp"
#include "output_common/testing.hpp"
#include "ovoid_testing.hpp"
#include "vtk_frames.hpp"
#include "vtk_writer.hpp"

using boost::property_tree::ptree;
using ovoid::Frame;
using ovoid::Quat;
using ovoid::Vec3;
using ovoid::output::VtkWriter;
using ovoid::output::testing::context_in;
using ovoid::output::testing::make_writer;

namespace {

constexpr double pi = 3.14159265358979323846;

ovoid::ParticleType type(const char* name, double a, double b, double c) {
  ovoid::ParticleType t;  // shape fields only: the writer reads nothing else
  t.name = name;
  t.a = a; t.b = b; t.c = c;
  return t;
}

// Three particles: a sphere, a prolate with axis a turned to +Y (90 deg about
// z) and one turned to +Z (-90 deg about y).
ovoid::ParticleStore three_particles(bool fluid) {
  ovoid::ParticleStore p;
  p.types = {type("sphere", 1e-3, 1e-3, 1e-3), type("rod", 3e-3, 1e-3, 1e-3)};
  if (fluid) p.enable_fluid();
  p.add(0, {0.01, 0.02, 0.03}, {}, {0.1, -0.2, 0.3}, {1, 2, 3});
  p.add(1, {-1e-3, 5e-3, 0.123456789}, ovoid::axis_angle({0, 0, 1}, pi / 2), {1.0 / 3, 0, 0}, {0, 0, -7});
  p.add(1, {0.5, 0.25, 0.125}, ovoid::axis_angle({0, 1, 0}, -pi / 2), {0, 0, -1}, {0.5, 0, 0});
  for (std::size_t i = 0; i < p.size(); ++i) {
    p.contact_force[i] = {1e-3 * i, -2e-3, 3.5};
    p.contacts[i] = static_cast<std::uint32_t>(2 * i + 1);
    if (fluid) p.fluid_force[i] = {0, 0, 4e-4 * (i + 1)};
  }
  return p;
}

ovoid::CellStore grid() {
  ovoid::CellStore c(3, 1, 2, {0, 0, 0}, {0.03, 0.01, 0.04});
  for (std::size_t i = 0; i < c.size(); ++i) {
    const double x = static_cast<double>(i);
    c.porosity[i] = 0.4 + 0.01 * x;
    c.pressure[i] = 100 * x + 0.5;
    c.gas_velocity[i] = {0.1 * x, 0.2 * x, 0.3 * x + 1};
    c.pressure_gradient[i] = {-x, 0, -9.81e3 / 3};
    c.drag_beta[i] = 1e4 * x;
  }
  return c;
}

ptree load_xml(const std::string& path) {
  std::istringstream in(ovoid::testing::read_file(path));
  ptree tree;
  boost::property_tree::read_xml(in, tree);  // throws when not well-formed
  return tree;
}

std::string attr(const ptree& node, const std::string& name) {
  return node.get<std::string>("<xmlattr>." + name);
}

// The DataArray called `name` among the children of `parent`.
const ptree& array_in(const ptree& parent, const std::string& name) {
  for (const auto& [tag, child] : parent)
    if (tag == "DataArray" && attr(child, "Name") == name) return child;
  throw std::runtime_error("no DataArray " + name);
}

// Values of a DataArray: binary is one base64 block of a UInt64 byte count
// followed by the values; ascii is whitespace-separated numbers.
template <class T>
std::vector<T> values_of(const ptree& array, const std::string& vtk_type, int components,
                         std::size_t tuples) {
  EXPECT_EQ(attr(array, "type"), vtk_type) << attr(array, "Name");
  EXPECT_EQ(attr(array, "NumberOfComponents"), std::to_string(components)) << attr(array, "Name");
  std::vector<T> values;
  if (attr(array, "format") == "binary") {
    const auto bytes = ovoid::output::base64_decode(array.data());
    std::uint64_t count = 0;
    EXPECT_GE(bytes.size(), sizeof count);
    std::memcpy(&count, bytes.data(), sizeof count);
    EXPECT_EQ(count, bytes.size() - sizeof count) << "header byte count of " << attr(array, "Name");
    values.resize(count / sizeof(T));
    if (count) std::memcpy(values.data(), bytes.data() + sizeof count, count);
  } else {
    EXPECT_EQ(attr(array, "format"), "ascii");
    std::istringstream in(array.data());
    for (T v; in >> v;) values.push_back(v);
  }
  EXPECT_EQ(values.size(), tuples * components) << attr(array, "Name");
  return values;
}

std::vector<double> flat(const std::vector<Vec3>& v) {
  std::vector<double> out;
  for (const Vec3& e : v) out.insert(out.end(), {e.x, e.y, e.z});
  return out;
}

Frame frame_of(const ovoid::ParticleStore* p, const ovoid::CellStore* c, std::uint64_t step, double t) {
  Frame f;
  f.particles = p;
  f.cells = c;
  f.step = step;
  f.time = t;
  return f;
}

const ptree& point_data(const ptree& vtp) { return vtp.get_child("VTKFile.PolyData.Piece.PointData"); }

// Checks every particle array of one .vtp against the store.
void expect_particles(const std::string& path, const ovoid::ParticleStore& p) {
  const ptree doc = load_xml(path);
  EXPECT_EQ(attr(doc.get_child("VTKFile"), "type"), "PolyData");
  EXPECT_EQ(attr(doc.get_child("VTKFile"), "header_type"), "UInt64");
  const ptree& piece = doc.get_child("VTKFile.PolyData.Piece");
  const std::size_t n = p.size();
  EXPECT_EQ(attr(piece, "NumberOfPoints"), std::to_string(n));
  EXPECT_EQ(attr(piece, "NumberOfVerts"), std::to_string(n));
  const ptree& pd = point_data(doc);
  EXPECT_EQ(values_of<double>(array_in(piece.get_child("Points"), "Points"), "Float64", 3, n), flat(p.position));
  EXPECT_EQ(values_of<std::uint64_t>(array_in(pd, "id"), "UInt64", 1, n), p.id);
  EXPECT_EQ(values_of<std::uint32_t>(array_in(pd, "type"), "UInt32", 1, n), p.type);
  EXPECT_EQ(values_of<double>(array_in(pd, "velocity"), "Float64", 3, n), flat(p.velocity));
  EXPECT_EQ(values_of<double>(array_in(pd, "angular_velocity"), "Float64", 3, n), flat(p.angular_velocity));
  EXPECT_EQ(values_of<double>(array_in(pd, "contact_force"), "Float64", 3, n), flat(p.contact_force));
  EXPECT_EQ(values_of<std::uint32_t>(array_in(pd, "contacts"), "UInt32", 1, n), p.contacts);
  std::vector<double> quat, semi;
  for (std::size_t i = 0; i < n; ++i) {
    const Quat q = p.orientation[i];
    quat.insert(quat.end(), {q.w, q.x, q.y, q.z});
    semi.insert(semi.end(), {p.type_of(i).a, p.type_of(i).b, p.type_of(i).c});
  }
  EXPECT_EQ(values_of<double>(array_in(pd, "orientation"), "Float64", 4, n), quat);
  EXPECT_EQ(values_of<double>(array_in(pd, "semi_axes"), "Float64", 3, n), semi);
  const ptree& verts = piece.get_child("Verts");
  EXPECT_EQ(values_of<std::int64_t>(array_in(verts, "connectivity"), "Int64", 1, n),
            (std::vector<std::int64_t>{0, 1, 2}));
  EXPECT_EQ(values_of<std::int64_t>(array_in(verts, "offsets"), "Int64", 1, n),
            (std::vector<std::int64_t>{1, 2, 3}));
}

// axis a and the shape tensor of the three particles: +X / diag(r, r, r);
// +Y / diag(1, 3, 1) mm; +Z / diag(1, 1, 3) mm (round-off of the rotations).
void expect_known_shapes(const ptree& pd) {
  const auto axis = values_of<double>(array_in(pd, "axis_a"), "Float64", 3, 3);
  const auto tensor = values_of<double>(array_in(pd, "shape_tensor"), "Float64", 9, 3);
  const std::vector<double> axis_expected = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  const std::vector<double> tensor_expected = {1e-3, 0, 0, 0, 1e-3, 0, 0, 0, 1e-3,  //
                                               1e-3, 0, 0, 0, 3e-3, 0, 0, 0, 1e-3,  //
                                               1e-3, 0, 0, 0, 1e-3, 0, 0, 0, 3e-3};
  for (std::size_t k = 0; k < axis.size(); ++k) EXPECT_NEAR(axis[k], axis_expected[k], 1e-15) << k;
  for (std::size_t k = 0; k < tensor.size(); ++k) EXPECT_NEAR(tensor[k], tensor_expected[k], 1e-18) << k;
}

}  // namespace

TEST(OutputVtk, BinaryParticleFileHoldsEveryArrayExactly) {
  const std::string dir = ovoid::testing::temp_dir("ovoid-vtk");
  const auto p = three_particles(false);
  auto w = make_writer<VtkWriter>({}, context_in(dir));
  w->write(frame_of(&p, nullptr, 7, 0.25));
  const std::string vtp = dir + "/particles_000000007.vtp";
  expect_particles(vtp, p);
  const ptree doc = load_xml(vtp);
  expect_known_shapes(point_data(doc));
  EXPECT_EQ(attr(array_in(point_data(doc), "id"), "format"), "binary");
  EXPECT_EQ(point_data(doc).count("DataArray"), 10u) << "no fluid_force without a fluid";
  const ptree& fields = doc.get_child("VTKFile.PolyData.FieldData");
  EXPECT_EQ(values_of<double>(array_in(fields, "TimeValue"), "Float64", 1, 1), std::vector<double>{0.25});
  EXPECT_FALSE(std::filesystem::exists(dir + "/cells.pvd")) << "no cells without a fluid";
}

TEST(OutputVtk, AsciiParticleFileHoldsTheSameValues) {
  const std::string dir = ovoid::testing::temp_dir("ovoid-vtk");
  const auto p = three_particles(false);
  auto w = make_writer<VtkWriter>({{"binary", "false"}}, context_in(dir));
  w->write(frame_of(&p, nullptr, 7, 0.25));
  const std::string vtp = dir + "/particles_000000007.vtp";
  expect_particles(vtp, p);
  const ptree doc = load_xml(vtp);
  expect_known_shapes(point_data(doc));
  EXPECT_EQ(attr(array_in(point_data(doc), "velocity"), "format"), "ascii");
}

// With a fluid: fluid_force per particle and the cell grid as ImageData whose
// cell order (i fastest, then j, then k) is the CellStore's.
TEST(OutputVtk, FluidScenesWriteFluidForceAndTheCellGrid) {
  const std::string dir = ovoid::testing::temp_dir("ovoid-vtk");
  const auto p = three_particles(true);
  const auto c = grid();
  auto w = make_writer<VtkWriter>({}, context_in(dir));
  w->write(frame_of(&p, &c, 3, 1e-3));
  const ptree vtp = load_xml(dir + "/particles_000000003.vtp");
  EXPECT_EQ(values_of<double>(array_in(point_data(vtp), "fluid_force"), "Float64", 3, 3), flat(p.fluid_force));

  const ptree vti = load_xml(dir + "/cells_000000003.vti");
  const ptree& image = vti.get_child("VTKFile.ImageData");
  EXPECT_EQ(attr(image, "WholeExtent"), "0 3 0 1 0 2");
  EXPECT_EQ(attr(image, "Origin"), "0 0 0");
  EXPECT_EQ(attr(image, "Spacing"), "0.01 0.01 0.02");
  const ptree& cd = image.get_child("Piece.CellData");
  EXPECT_EQ(values_of<double>(array_in(cd, "porosity"), "Float64", 1, 6), c.porosity);
  EXPECT_EQ(values_of<double>(array_in(cd, "pressure"), "Float64", 1, 6), c.pressure);
  EXPECT_EQ(values_of<double>(array_in(cd, "gas_velocity"), "Float64", 3, 6), flat(c.gas_velocity));
  EXPECT_EQ(values_of<double>(array_in(cd, "pressure_gradient"), "Float64", 3, 6), flat(c.pressure_gradient));
  EXPECT_EQ(values_of<double>(array_in(cd, "drag_beta"), "Float64", 1, 6), c.drag_beta);
}

// After every frame both collections are valid and list every frame so far,
// with timestep = simulated time and existing files; a repeated step is not
// listed twice; finish() adds a final frame the interval skipped.
TEST(OutputVtk, CollectionsListEveryFrameAfterEachWrite) {
  const std::string dir = ovoid::testing::temp_dir("ovoid-vtk");
  const auto p = three_particles(true);
  const auto c = grid();
  auto w = make_writer<VtkWriter>({{"prefix", "bed."}}, context_in(dir));
  const double times[] = {0, 1e-4, 2e-4};
  for (int f = 0; f < 3; ++f) {
    w->write(frame_of(&p, &c, 100 * f, times[f]));
    for (const char* kind : {"particles", "cells"}) {
      const ptree pvd = load_xml(dir + "/bed." + kind + ".pvd");
      const ptree& col = pvd.get_child("VTKFile.Collection");
      ASSERT_EQ(col.count("DataSet"), static_cast<std::size_t>(f + 1)) << kind;
      int k = 0;
      for (const auto& [tag, ds] : col) {
        EXPECT_EQ(std::stod(attr(ds, "timestep")), times[k]);
        EXPECT_TRUE(std::filesystem::exists(dir + "/" + attr(ds, "file"))) << attr(ds, "file");
        ++k;
      }
    }
  }
  w->write(frame_of(&p, &c, 200, 2e-4));
  w->finish(frame_of(&p, &c, 250, 2.5e-4), "ok");
  const ptree pvd = load_xml(dir + "/bed.particles.pvd");
  ASSERT_EQ(pvd.get_child("VTKFile.Collection").count("DataSet"), 4u);
  EXPECT_EQ(attr(pvd.get_child("VTKFile.Collection").back().second, "file"), "bed.particles_000000250.vtp");
  for (const auto& e : std::filesystem::directory_iterator(dir))
    EXPECT_NE(e.path().extension(), ".tmp") << e.path();
}

// A run continued from step 100 in the folder of one that got to step 300:
// both collections keep the frames up to 100 and then list the
// continuation's, as one writer given the same frames without a restart
// (the reference) lists them; the same step is not listed twice.
TEST(OutputVtk, ResumedCollectionsKeepTheFramesUpToTheRestartStep) {
  const std::string dir = ovoid::testing::temp_dir("ovoid-vtk");
  const std::string ref = ovoid::testing::temp_dir("ovoid-vtk");
  const auto p = three_particles(true);
  const auto c = grid();
  {
    auto dead = make_writer<VtkWriter>({}, context_in(dir));
    for (int s = 0; s <= 300; s += 100) dead->write(frame_of(&p, &c, s, 1e-6 * s));
  }  // no finish: killed
  auto straight = make_writer<VtkWriter>({}, context_in(ref));
  auto resumed = make_writer<VtkWriter>({}, context_in(dir));
  for (int s = 0; s <= 100; s += 100) straight->write(frame_of(&p, &c, s, 1e-6 * s));
  resumed->resume(frame_of(&p, &c, 100, 1e-4));
  for (const char* kind : {"/particles.pvd", "/cells.pvd"})
    EXPECT_EQ(ovoid::testing::read_file(dir + kind), ovoid::testing::read_file(ref + kind)) << kind << ": 0 and 100";
  resumed->write(frame_of(&p, &c, 100, 1e-4));  // the restart step again
  for (auto* w : {resumed.get(), straight.get()}) {
    w->write(frame_of(&p, &c, 200, 2.5e-4));
    w->finish(frame_of(&p, &c, 250, 3e-4), "completed");
  }
  for (const char* kind : {"/particles.pvd", "/cells.pvd"})
    EXPECT_EQ(ovoid::testing::read_file(dir + kind), ovoid::testing::read_file(ref + kind)) << kind;
  ovoid::Figures r;
  resumed->report(r);
  EXPECT_EQ(r.find("particle_frames")->value, 4) << "0, 100, 200, 250";
}

TEST(OutputVtk, ParticlesOrCellsCanBeSwitchedOff) {
  const std::string dir = ovoid::testing::temp_dir("ovoid-vtk");
  const auto p = three_particles(true);
  const auto c = grid();
  auto w = make_writer<VtkWriter>({{"particles", "false"}}, context_in(dir));
  w->write(frame_of(&p, &c, 1, 0.1));
  EXPECT_FALSE(std::filesystem::exists(dir + "/particles.pvd"));
  EXPECT_TRUE(std::filesystem::exists(dir + "/cells_000000001.vti"));
}

// An empty store is still a valid file with zero points.
TEST(OutputVtk, EmptyStoreGivesZeroPoints) {
  const std::string dir = ovoid::testing::temp_dir("ovoid-vtk");
  ovoid::ParticleStore p;
  auto w = make_writer<VtkWriter>({}, context_in(dir));
  w->write(frame_of(&p, nullptr, 0, 0));
  const ptree doc = load_xml(dir + "/particles_000000000.vtp");
  EXPECT_EQ(attr(doc.get_child("VTKFile.PolyData.Piece"), "NumberOfPoints"), "0");
  EXPECT_TRUE(values_of<double>(array_in(point_data(doc), "velocity"), "Float64", 3, 0).empty());
}

// For any orientation the tensor is symmetric, has trace a+b+c and maps each
// body axis (in the world frame) to itself times its semi-axis.
TEST(OutputVtk, ShapeTensorHasTheBodyAxesAsEigenvectors) {
  const Quat q = ovoid::normalized(Quat{0.3, -0.5, 0.7, 0.2});
  const double semi[3] = {2.5e-3, 1e-3, 0.4e-3};
  double s[9];
  ovoid::output::shape_tensor(q, semi[0], semi[1], semi[2], s);
  EXPECT_NEAR(s[0] + s[4] + s[8], semi[0] + semi[1] + semi[2], 1e-18);
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(s[3 * r + c], s[3 * c + r], 1e-18);
  const Vec3 body[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  for (int k = 0; k < 3; ++k) {
    const Vec3 e = ovoid::rotate(q, body[k]);
    for (int r = 0; r < 3; ++r)
      EXPECT_NEAR(s[3 * r] * e.x + s[3 * r + 1] * e.y + s[3 * r + 2] * e.z, semi[k] * e[r], 1e-18);
  }
}

TEST(OutputVtk, RefusesAPathAsPrefix) {
  const std::string dir = ovoid::testing::temp_dir("ovoid-vtk");
  EXPECT_THROW(make_writer<VtkWriter>({{"prefix", "a/b"}}, context_in(dir)), std::invalid_argument);
}

TEST(OutputVtk, LoadsByName) {
  const std::string dir = ovoid::testing::temp_dir("ovoid-vtk");
  auto w = ovoid::testing::make_plugin<ovoid::Writer>("output", "vtk", {{"binary", "false"}}, context_in(dir));
  ASSERT_NE(w, nullptr);
  const auto p = three_particles(false);
  w->finish(frame_of(&p, nullptr, 5, 0.5), "ok");
  expect_particles(dir + "/particles_000000005.vtp", p);
}
