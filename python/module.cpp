// The compiled part of the Python module `wetdem` (python/wetdem/__init__.py is its front): the closed forms,
// the bridge laws, scenes, the suction test, the SWCC fits and a reader of the HDF5 files wetdem writes.
// SI units throughout (m, Pa, N/m, rad, m^3, N), as in the library. Errors: wetdem's InputError becomes
// ValueError, CheckFailure RuntimeError, with the library's message (which names the value and what is
// allowed).
#include "bridge/law.hpp"
#include "build_info.hpp"
#include "closedform/lattice_state.hpp"
#include "core/compiler.hpp"
#include "core/errors.hpp"
#include "core/version.hpp"
#include "hydraulics/swcc_fit.hpp"
#include "io/packing_import.hpp"
#include "scene/parse.hpp"
#include "scene/scene_runner.hpp"

#include <cmath>
#include <hdf5.h>
#include <iostream>
#include <memory>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>
#include <string>
#include <vector>

namespace py = pybind11;
using namespace wetdem;

namespace {

using Doubles = py::array_t<double, py::array::c_style | py::array::forcecast>;

closedform::Packing packing_from_name(const std::string& name) {
  // the scene's names and the closed form's (closedform::parse_packing): one vocabulary
  if (name == "simple_cubic" || name == "cubic") return closedform::Packing::simple_cubic;
  if (name == "fcc" || name == "tetrahedral") return closedform::Packing::tetrahedral;
  throw InputError("packing = '" + name + "': allowed: simple_cubic (alias cubic), fcc (alias tetrahedral)");
}

// Wang & Li (2015) eqs. (11)-(15) at every suction of `suction` (Pa): arrays of the same shape.
py::dict closed_form(const std::string& packing, double diameter, const Doubles& suction,
                     double surface_tension, const std::string& constants) {
  const auto p = packing_from_name(packing);
  const auto c = closedform::parse_constants(constants);
  const auto n = static_cast<std::size_t>(suction.size());
  std::vector<py::ssize_t> shape(suction.shape(), suction.shape() + suction.ndim());
  Doubles s_out(shape), theta(shape), sr(shape), stress(shape);
  py::array_t<bool> fused(shape);
  const double* su = suction.data();
  double critical_angle = 0.0, critical_suction = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const auto st = closedform::lattice_state(p, c, diameter, su[i], surface_tension);
    s_out.mutable_data()[i] = st.dimensionless_suction;
    theta.mutable_data()[i] = st.filling_angle;
    sr.mutable_data()[i] = st.saturation;
    stress.mutable_data()[i] = st.suction_stress;
    fused.mutable_data()[i] = st.fused;
    critical_angle = st.critical_filling_angle;
    critical_suction = st.critical_suction;
  }
  py::dict d;
  d["suction_Pa"] = suction;
  d["dimensionless_suction"] = s_out;
  d["filling_angle"] = theta;
  d["saturation"] = sr;
  d["suction_stress_Pa"] = stress;
  d["fused"] = fused;
  d["critical_filling_angle"] = critical_angle;
  d["critical_suction_Pa"] = critical_suction;
  return d;
}

// A bridge law by name, evaluated on arrays (broadcast by the Python front to one shape).
class PyBridgeLaw {
public:
  PyBridgeLaw(const std::string& name, const std::string& table_file, const std::string& volume_law)
      : law_(bridge::make_bridge_law(name, {table_file, volume_law})) {}
  std::string name() const { return std::string(law_->name()); }

  py::dict evaluate(const Doubles& r1, const Doubles& r2, const Doubles& gap, const Doubles& suction,
                    const Doubles& contact_angle, const Doubles& surface_tension) const {
    const auto n = static_cast<std::size_t>(r1.size());
    for (const Doubles* a : {&r2, &gap, &suction, &contact_angle, &surface_tension})
      if (static_cast<std::size_t>(a->size()) != n)
        throw InputError("bridge arrays differ in size (broadcast them to one shape)");
    std::vector<bridge::BridgeQuery> q(n);
    for (std::size_t i = 0; i < n; ++i)
      q[i] = {r1.data()[i],
              r2.data()[i],
              gap.data()[i],
              suction.data()[i],
              contact_angle.data()[i],
              surface_tension.data()[i]};
    std::vector<bridge::BridgeState> out(n);
    {
      py::gil_scoped_release release;
      law_->evaluate_many(q, out);
    }
    std::vector<py::ssize_t> shape(r1.shape(), r1.shape() + r1.ndim());
    py::array_t<bool> exists(shape);
    for (std::size_t i = 0; i < n; ++i)
      exists.mutable_data()[i] = out[i].exists;
    py::dict d;
    d["exists"] = exists;
    for (const bridge::BridgeStateField& f : bridge::bridge_state_fields) {
      Doubles values(shape);
      for (std::size_t i = 0; i < n; ++i)
        values.mutable_data()[i] = out[i].*f.member;
      d[f.name] = values;
    }
    return d;
  }

  double rupture_gap(double r1, double r2, double suction, double contact_angle,
                     double surface_tension) const {
    return law_->rupture_gap(r1, r2, suction, contact_angle, surface_tension);
  }

private:
  std::unique_ptr<bridge::BridgeLaw> law_;
};

py::dict records_dict(const std::vector<capillary::SuctionRecord>& records) {
  const auto n = static_cast<py::ssize_t>(records.size());
  const auto column = [&](auto field) {
    Doubles a(n);
    for (py::ssize_t i = 0; i < n; ++i)
      a.mutable_data()[i] = static_cast<double>(field(records[static_cast<std::size_t>(i)]));
    return a;
  };
  py::dict d;
  d["suction_Pa"] = column([](const auto& r) { return r.suction; });
  d["saturation"] = column([](const auto& r) { return r.saturation; });
  d["water_content"] = column([](const auto& r) { return r.water_content; });
  d["volumetric_water_content"] = column([](const auto& r) { return r.volumetric_water_content; });
  d["suction_stress_Pa"] = column([](const auto& r) { return r.suction_stress; });
  d["mean_fusion_number"] = column([](const auto& r) { return r.mean_fusion_number; });
  d["bridges"] = column([](const auto& r) { return r.bridges; });
  d["porosity"] = column([](const auto& r) { return r.porosity; });
  d["coordination"] = column([](const auto& r) { return r.coordination; });
  d["flooded_fraction"] = column([](const auto& r) { return r.flooded_fraction; });
  d["overfilled"] = column([](const auto& r) { return r.overfilled ? 1.0 : 0.0; });
  d["relaxation_steps"] = column([](const auto& r) { return r.relaxation_steps; });
  d["equilibrium"] = column([](const auto& r) { return r.equilibrium ? 1.0 : 0.0; });
  d["mean_stress_Pa"] = column([](const auto& r) { return r.mean_stress; });
  Doubles stress({n, py::ssize_t{3}, py::ssize_t{3}});
  for (py::ssize_t i = 0; i < n; ++i)
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b)
        stress.mutable_data()[i * 9 + a * 3 + b] =
            records[static_cast<std::size_t>(i)].capillary_stress(a, b);
  d["capillary_stress_Pa"] = stress;
  return d;
}

// The final packing (as the result .h5 stores it, docs/h5-layout.md): position (N, 3) folded into the cell,
// radius (N,), cell_lengths and cell_origin (3,), m.
void add_packing(py::dict& d, const dem::Packing& pk) {
  const auto n = static_cast<py::ssize_t>(pk.particles.size());
  py::array_t<double> position({n, py::ssize_t{3}}), radius(n), lengths(3), origin(3);
  for (py::ssize_t i = 0; i < n; ++i) {
    const dem::Vec3 x = pk.cell.wrap(pk.particles.position[static_cast<std::size_t>(i)]);
    for (int a = 0; a < 3; ++a)
      position.mutable_data()[3 * i + a] = x[a];
    radius.mutable_data()[i] = pk.particles.radius[static_cast<std::size_t>(i)];
  }
  for (int a = 0; a < 3; ++a) {
    lengths.mutable_data()[a] = pk.cell.lengths()[a];
    origin.mutable_data()[a] = pk.cell.origin()[a];
  }
  d["position"] = position;
  d["radius"] = radius;
  d["cell_lengths"] = lengths;
  d["cell_origin"] = origin;
}

py::dict run_scene(const scene::Scene& s, const std::string& out_dir, bool vtk, bool quiet) {
  scene::RunOptions options;
  options.out_dir = out_dir;
  options.vtk = vtk;
  if (!quiet) {
    options.progress = [](const std::string& line) { std::cerr << line << '\n'; };
    options.status = [](const scene::ProgressStatus& st) { std::cerr << scene::status_line(st) << '\n'; };
  }
  scene::RunSummary summary;
  {
    py::gil_scoped_release release;
    summary = scene::run_scene(s, options);
  }
  py::dict d = records_dict(summary.records);
  d["scene_name"] = s.name;
  d["particles"] = summary.particles;
  d["initial_porosity"] = summary.porosity;
  std::vector<std::string> written;
  for (const auto& p : summary.written)
    written.push_back(p.string());
  d["written"] = written;
  add_packing(d, summary.packing);
  d["packing_seconds"] = summary.packing_seconds;
  d["suction_test_seconds"] = summary.suction_test_seconds;
  return d;
}

py::dict fit_curve(const std::string& model, const Doubles& suction, const Doubles& water,
                   std::optional<double> fix_residual, std::optional<double> fix_saturated) {
  using namespace hydraulics;
  const std::span<const double> s(suction.data(), static_cast<std::size_t>(suction.size()));
  const std::span<const double> w(water.data(), static_cast<std::size_t>(water.size()));
  FitOptions fo;
  fo.fixed_residual = fix_residual;
  fo.fixed_saturated = fix_saturated;
  const FitResult r = fit_retention_curve(parse_retention_model(model), s, w, fo);
  py::dict d, params, errors;
  d["model"] = short_name(r.model);
  d["converged"] = r.converged;
  d["message"] = r.message;
  d["points"] = r.points;
  for (const auto& p : r.parameters) {
    params[p.name.c_str()] = p.value;
    errors[p.name.c_str()] = p.standard_error ? py::cast(*p.standard_error) : py::none();
  }
  d["parameters"] = params;
  d["standard_errors"] = errors;
  d["r_squared"] = r.r_squared;
  d["rmse"] = r.rmse;
  d["air_entry_inverse_alpha_Pa"] =
      r.air_entry.inverse_alpha ? py::cast(*r.air_entry.inverse_alpha) : py::none();
  d["air_entry_tangent_Pa"] = r.air_entry.tangent ? py::cast(*r.air_entry.tangent) : py::none();
  // the fitted curve as a callable's values are computed by the front (wetdem.fit) through `fit_water`
  return d;
}

// The fitted model's water value at each suction (Pa), from the parameters wetdem.fit returned.
Doubles fit_water(const std::string& model, const py::dict& p, const Doubles& suction) {
  using namespace hydraulics;
  const auto get = [&](const char* k) { return p[k].cast<double>(); };
  Doubles out(std::vector<py::ssize_t>(suction.shape(), suction.shape() + suction.ndim()));
  const auto m = parse_retention_model(model);
  for (py::ssize_t i = 0; i < suction.size(); ++i) {
    const double s = suction.data()[i];
    double w = 0.0;
    if (m == RetentionModel::van_genuchten) {
      const double n = get("n");
      const double mm = p.contains("m") ? get("m") : 1.0 - 1.0 / n;
      w = get("residual") +
          (get("saturated") - get("residual")) * vg_effective_saturation(s, get("alpha"), n, mm);
    } else if (m == RetentionModel::brooks_corey) {
      w = get("residual") +
          (get("saturated") - get("residual")) * bc_effective_saturation(s, get("air_entry"), get("lambda"));
    } else {
      w = get("residual") +
          (get("saturated") - get("residual")) * fx_effective_saturation(s, get("a"), get("n"), get("m"));
    }
    out.mutable_data()[i] = w;
  }
  return out;
}

// ---- HDF5: every dataset and attribute of a file wetdem wrote (results, snapshots, tables, VTKHDF) ----

struct H5Collect {
  py::dict datasets;
  py::dict attributes; // "<object path>" -> {name: value}
};

py::object read_attribute(hid_t attr) {
  const hid_t type = H5Aget_type(attr);
  const hid_t space = H5Aget_space(attr);
  const hssize_t n = H5Sget_simple_extent_npoints(space);
  py::object value = py::none();
  const H5T_class_t cls = H5Tget_class(type);
  if (cls == H5T_STRING) {
    if (H5Tis_variable_str(type) > 0) {
      char* s = nullptr;
      const hid_t mem = H5Tcopy(H5T_C_S1);
      H5Tset_size(mem, H5T_VARIABLE);
      if (H5Aread(attr, mem, &s) >= 0 && s) {
        value = py::str(s);
        H5free_memory(s);
      }
      H5Tclose(mem);
    } else {
      std::string s(H5Tget_size(type), '\0');
      if (H5Aread(attr, type, s.data()) >= 0) value = py::str(s.c_str());
    }
  } else if (cls == H5T_INTEGER) {
    std::vector<long long> v(static_cast<std::size_t>(n));
    H5Aread(attr, H5T_NATIVE_LLONG, v.data());
    value = n == 1 ? py::object(py::int_(v[0])) : py::object(py::cast(v));
  } else if (cls == H5T_FLOAT) {
    std::vector<double> v(static_cast<std::size_t>(n));
    H5Aread(attr, H5T_NATIVE_DOUBLE, v.data());
    value = n == 1 ? py::object(py::float_(v[0])) : py::object(Doubles(n, v.data()));
  }
  H5Sclose(space);
  H5Tclose(type);
  return value;
}

herr_t collect_attribute(hid_t object, const char* name, const H5A_info_t*, void* data) {
  auto* dict = static_cast<py::dict*>(data);
  const hid_t attr = H5Aopen(object, name, H5P_DEFAULT);
  if (attr < 0) return 0;
  (*dict)[name] = read_attribute(attr);
  H5Aclose(attr);
  return 0;
}

py::object read_dataset(hid_t ds) {
  const hid_t type = H5Dget_type(ds);
  const hid_t space = H5Dget_space(ds);
  const int rank = H5Sget_simple_extent_ndims(space);
  std::vector<hsize_t> dims(static_cast<std::size_t>(std::max(rank, 0)));
  H5Sget_simple_extent_dims(space, dims.data(), nullptr);
  std::vector<py::ssize_t> shape(dims.begin(), dims.end());
  py::object out = py::none();
  const H5T_class_t cls = H5Tget_class(type);
  if (cls == H5T_FLOAT) {
    Doubles a(shape);
    H5Dread(ds, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, a.mutable_data());
    out = a;
  } else if (cls == H5T_INTEGER) {
    py::array_t<long long> a(shape);
    H5Dread(ds, H5T_NATIVE_LLONG, H5S_ALL, H5S_ALL, H5P_DEFAULT, a.mutable_data());
    out = a;
  } else if (cls == H5T_STRING && H5Tis_variable_str(type) <= 0 && rank == 0) {
    std::string s(H5Tget_size(type), '\0');
    H5Dread(ds, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, s.data());
    out = py::str(s.c_str());
  }
  H5Sclose(space);
  H5Tclose(type);
  return out;
}

herr_t visit_object(hid_t root, const char* name, const H5O_info_t* info, void* data) {
  auto* c = static_cast<H5Collect*>(data);
  const std::string path = std::string(name) == "." ? "/" : "/" + std::string(name);
  py::dict attrs;
  const hid_t obj = H5Oopen(root, name, H5P_DEFAULT);
  if (obj < 0) return 0;
  H5Aiterate2(obj, H5_INDEX_NAME, H5_ITER_INC, nullptr, collect_attribute, &attrs);
  if (!attrs.empty()) c->attributes[path.c_str()] = attrs;
  if (info->type == H5O_TYPE_DATASET) {
    py::object v = read_dataset(obj);
    if (!v.is_none()) c->datasets[path.c_str()] = v;
  }
  H5Oclose(obj);
  return 0;
}

py::dict read_h5(const std::string& file) {
  H5E_auto2_t func = nullptr;
  void* client = nullptr;
  H5Eget_auto2(H5E_DEFAULT, &func, &client);
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); // our own message instead of HDF5's stack dump
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (f < 0) {
    H5Eset_auto2(H5E_DEFAULT, func, client);
    throw InputError(file + ": cannot be opened as an HDF5 file (missing, unreadable or not HDF5)");
  }
  H5Collect c;
  H5Ovisit2(f, H5_INDEX_NAME, H5_ITER_INC, visit_object, &c, H5O_INFO_BASIC); // HDF5 1.10 (Debian 12)
  H5Fclose(f);
  H5Eset_auto2(H5E_DEFAULT, func, client);
  py::dict d;
  d["datasets"] = c.datasets;
  d["attributes"] = c.attributes;
  return d;
}

// A packing file (io/packing_import.hpp): centres (N, 3), radii (N,), as written (no unit applied).
py::dict read_packing(const std::string& file, const std::string& format) {
  const auto f = format.empty() ? io::packing_format_of(file) : io::parse_packing_format(format);
  const io::ImportedPacking p = io::read_packing_file(file, f);
  const auto n = static_cast<py::ssize_t>(p.radius.size());
  Doubles centre({n, py::ssize_t{3}});
  for (py::ssize_t i = 0; i < n; ++i)
    for (int a = 0; a < 3; ++a)
      centre.mutable_data()[i * 3 + a] = p.centre[static_cast<std::size_t>(i)][static_cast<std::size_t>(a)];
  py::dict d;
  d["centre"] = centre;
  d["radius"] = Doubles(n, p.radius.data());
  d["density"] = Doubles(static_cast<py::ssize_t>(p.density.size()), p.density.data());
  d["box_lo"] = p.box_lo ? py::cast(*p.box_lo) : py::none();
  d["box_hi"] = p.box_hi ? py::cast(*p.box_hi) : py::none();
  return d;
}

} // namespace

PYBIND11_MODULE(_wetdem, m) {
  m.doc() = "wetdem's compiled core: closed forms, bridge laws, scenes, runs, fits, HDF5 reading (SI units)";
  py::register_exception<InputError>(m, "InputError", PyExc_ValueError);
  py::register_exception<CheckFailure>(m, "CheckFailure", PyExc_RuntimeError);
  m.attr("__version__") = version_string;
  m.attr("build_commit") = build_commit;
  m.attr("compiler") = wetdem::compiler_text();

  m.def("closed_form", &closed_form, py::arg("packing"), py::arg("diameter"), py::arg("suction"),
        py::arg("surface_tension"), py::arg("constants"),
        "Wang & Li (2015) eqs. (11)-(15): filling angle, Sr and suction stress of a regular packing");
  m.def("bridge_law_names", &bridge::bridge_law_names, "The names of the bridge laws, in a fixed order");

  py::class_<PyBridgeLaw>(m, "BridgeLaw")
      .def(py::init<const std::string&, const std::string&, const std::string&>(), py::arg("name"),
           py::arg("table_file") = "", py::arg("volume_law") = "toroidal")
      .def_property_readonly("name", &PyBridgeLaw::name)
      .def("_evaluate", &PyBridgeLaw::evaluate)
      .def("rupture_gap", &PyBridgeLaw::rupture_gap, py::arg("r1"), py::arg("r2"), py::arg("suction"),
           py::arg("contact_angle") = 0.0, py::arg("surface_tension") = 0.0728,
           "The largest gap (m) at which a stable bridge exists at this suction (Pa)");

  py::class_<scene::Scene>(m, "Scene")
      .def_readonly("name", &scene::Scene::name)
      .def_readonly("file", &scene::Scene::file)
      .def_readonly("text", &scene::Scene::text)
      .def_readonly("seed", &scene::Scene::seed)
      .def("__repr__",
           [](const scene::Scene& s) { return "<wetdem.Scene '" + s.name + "' from " + s.file + ">"; });
  m.def(
      "load_scene", [](const std::string& f) { return scene::load_scene(f); }, py::arg("file"));
  m.def("parse_scene", &scene::parse_scene, py::arg("text"), py::arg("file_name"));
  m.def("run_scene", &run_scene, py::arg("scene"), py::arg("out_dir"), py::arg("vtk") = false,
        py::arg("quiet") = true);
  m.def("fit", &fit_curve, py::arg("model"), py::arg("suction"), py::arg("water"),
        py::arg("fix_residual") = std::nullopt, py::arg("fix_saturated") = std::nullopt);
  m.def("fit_water", &fit_water, py::arg("model"), py::arg("parameters"), py::arg("suction"));
  m.def("read_h5", &read_h5, py::arg("file"));
  m.def("read_packing", &read_packing, py::arg("file"), py::arg("format") = "");
}
