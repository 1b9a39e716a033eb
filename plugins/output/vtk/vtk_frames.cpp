#include "vtk_frames.hpp"

#include <vector>

namespace ovoid::output {

namespace {

std::vector<double> flatten(const std::vector<Vec3>& v, std::size_t n) {
  std::vector<double> flat;
  flat.reserve(3 * n);
  for (std::size_t i = 0; i < n; ++i) flat.insert(flat.end(), {v[i].x, v[i].y, v[i].z});
  return flat;
}

template <class T>
std::vector<T> first(const std::vector<T>& v, std::size_t n) {
  return std::vector<T>(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(n));
}

// TimeValue is the field-data name ParaView reads as the time of a lone file.
void append_time_fields(std::string& out, std::uint64_t step, double time_s, VtkEncoding enc) {
  out += "<FieldData>\n";
  append_data_array(out, "TimeValue", 1, std::vector<double>{time_s}, enc, " NumberOfTuples=\"1\"");
  append_data_array(out, "step", 1, std::vector<std::uint64_t>{step}, enc, " NumberOfTuples=\"1\"");
  out += "</FieldData>\n";
}

// Orientation (w, x, y, z), axis a in the world frame, semi-axes and shape tensor.
void append_shape_arrays(std::string& out, const ParticleStore& p, std::size_t n, VtkEncoding enc) {
  std::vector<double> quat, axis_a, semi_axes, tensor;
  quat.reserve(4 * n); axis_a.reserve(3 * n); semi_axes.reserve(3 * n); tensor.reserve(9 * n);
  for (std::size_t i = 0; i < n; ++i) {
    const Quat q = p.orientation[i];
    const ParticleType& t = p.type_of(i);
    const Vec3 ax = rotate(q, Vec3{1, 0, 0});
    double s[9];
    shape_tensor(q, t.a, t.b, t.c, s);
    quat.insert(quat.end(), {q.w, q.x, q.y, q.z});
    axis_a.insert(axis_a.end(), {ax.x, ax.y, ax.z});
    semi_axes.insert(semi_axes.end(), {t.a, t.b, t.c});
    tensor.insert(tensor.end(), s, s + 9);
  }
  append_data_array(out, "orientation", 4, quat, enc);
  append_data_array(out, "axis_a", 3, axis_a, enc);
  append_data_array(out, "semi_axes", 3, semi_axes, enc);
  append_data_array(out, "shape_tensor", 9, tensor, enc);
}

void append_point_data(std::string& out, const ParticleStore& p, std::size_t n, VtkEncoding enc) {
  out += "<PointData Scalars=\"type\" Vectors=\"velocity\" Tensors=\"shape_tensor\">\n";
  append_data_array(out, "id", 1, first(p.id, n), enc);
  append_data_array(out, "type", 1, first(p.type, n), enc);
  append_data_array(out, "velocity", 3, flatten(p.velocity, n), enc);
  append_data_array(out, "angular_velocity", 3, flatten(p.angular_velocity, n), enc);
  append_shape_arrays(out, p, n, enc);
  append_data_array(out, "contact_force", 3, flatten(p.contact_force, n), enc);
  append_data_array(out, "contacts", 1, first(p.contacts, n), enc);
  if (p.has_fluid()) append_data_array(out, "fluid_force", 3, flatten(p.fluid_force, n), enc);
  out += "</PointData>\n";
}

void append_vertices(std::string& out, std::size_t n, VtkEncoding enc) {
  std::vector<std::int64_t> connectivity(n), offsets(n);
  for (std::size_t i = 0; i < n; ++i) {
    connectivity[i] = static_cast<std::int64_t>(i);
    offsets[i] = static_cast<std::int64_t>(i + 1);
  }
  out += "<Verts>\n";
  append_data_array(out, "connectivity", 1, connectivity, enc);
  append_data_array(out, "offsets", 1, offsets, enc);
  out += "</Verts>\n";
}

std::string triple(Vec3 v) {
  std::string s;
  append_number(s, v.x);
  s += ' ';
  append_number(s, v.y);
  s += ' ';
  append_number(s, v.z);
  return s;
}

}  // namespace

void shape_tensor(Quat q, double a, double b, double c, double out[9]) {
  double R[9];
  rotation_matrix(q, R);
  const double d[3] = {a, b, c};
  for (int r = 0; r < 3; ++r)
    for (int col = 0; col < 3; ++col) {
      double sum = 0;
      for (int k = 0; k < 3; ++k) sum += R[3 * r + k] * d[k] * R[3 * col + k];
      out[3 * r + col] = sum;
    }
}

std::string particles_vtp(const ParticleStore& p, std::uint64_t step, double time_s, VtkEncoding enc) {
  const std::size_t n = p.owned();
  const std::string count = std::to_string(n);
  std::string out = vtk_file_open("PolyData");
  out += "<PolyData>\n";
  append_time_fields(out, step, time_s, enc);
  out += "<Piece NumberOfPoints=\"" + count + "\" NumberOfVerts=\"" + count +
         "\" NumberOfLines=\"0\" NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n";
  append_point_data(out, p, n, enc);
  out += "<Points>\n";
  append_data_array(out, "Points", 3, flatten(p.position, n), enc);
  out += "</Points>\n";
  append_vertices(out, n, enc);
  out += "</Piece>\n</PolyData>\n</VTKFile>\n";
  return out;
}

std::string cells_vti(const CellStore& c, std::uint64_t step, double time_s, VtkEncoding enc) {
  const std::string extent =
      "0 " + std::to_string(c.nx) + " 0 " + std::to_string(c.ny) + " 0 " + std::to_string(c.nz);
  const std::size_t n = c.size();
  std::string out = vtk_file_open("ImageData");
  out += "<ImageData WholeExtent=\"" + extent + "\" Origin=\"" + triple(c.lo) + "\" Spacing=\"" +
         triple(c.spacing) + "\" Direction=\"1 0 0 0 1 0 0 0 1\">\n";
  append_time_fields(out, step, time_s, enc);
  out += "<Piece Extent=\"" + extent + "\">\n";
  out += "<CellData Scalars=\"porosity\" Vectors=\"gas_velocity\">\n";
  append_data_array(out, "porosity", 1, c.porosity, enc);
  append_data_array(out, "gas_velocity", 3, flatten(c.gas_velocity, n), enc);
  append_data_array(out, "pressure", 1, c.pressure, enc);
  append_data_array(out, "pressure_gradient", 3, flatten(c.pressure_gradient, n), enc);
  append_data_array(out, "drag_beta", 1, c.drag_beta, enc);
  out += "</CellData>\n</Piece>\n</ImageData>\n</VTKFile>\n";
  return out;
}

}  // namespace ovoid::output
