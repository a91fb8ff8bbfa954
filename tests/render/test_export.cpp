// ParaView export: .vtu / .vtp / .vti round trips through VTK's XML readers for each compression,
// the .pvd series and its step * dt times, and .vtu pieces. Failures (a run killed between write
// and rename, damaged or missing files): test_export_failures.cpp; the column, the ParaView script,
// VTK's own readers and particle files as initial states: test_export_readers.cpp.
#include <gtest/gtest.h>

#include "tests/render/export_test_support.h"

namespace {

using namespace export_test;

// --- Round trips, for each compression ---

class ExportRoundTrip : public ExportTest,
                        public ::testing::WithParamInterface<sim::VtkCompression> {};

TEST_P(ExportRoundTrip, ParticlesReadBackBitExact) {
  const sim::Snapshot s = make_snapshot(300, 1.25 + 1e-15, 6250);
  for (const sim::ParticleFormat format : kFormats) {
    const fs::path p = dir_ / (std::string("p") + render::particle_extension(format));
    SCOPED_TRACE(p.filename().string());
    render::write_particles(s, p, {GetParam(), format});
    const auto back = render::read_particles_snapshot(p);
    ASSERT_NE(back, nullptr);
    expect_same_particles(*back, s);
    EXPECT_EQ(back->diagnostics.step, 0);  // diagnostics left default
    EXPECT_EQ(back->diagnostics.kinetic_energy, 0.0);
    EXPECT_FALSE(fs::exists(p.string() + ".tmp"));
  }
}

// A particle file of make_snapshot(300, ...) as inspect_vtk_file sees it, in either format.
void expect_particle_file(const fs::path& p, const sim::Snapshot& s, const char* data_type,
                          sim::VtkCompression compression) {
  const render::VtkFileInfo info = render::inspect_vtk_file(p);
  EXPECT_EQ(info.data_type, data_type);
  EXPECT_EQ(info.points, 300);
  EXPECT_EQ(info.cells, 300);  // one vertex cell per particle, nothing else
  EXPECT_EQ(info.vertex_cells, 300);
  ASSERT_EQ(info.arrays.size(), 6u + 7u);
  expect_arrays(info, "point",
                {{"id", "Int64", 1},
                 {"group", "Int32", 1},
                 {"radius", "Float64", 1},
                 {"velocity", "Float64", 3},
                 {"angular_velocity", "Float64", 3},
                 {"force", "Float64", 3}},
                300);
  expect_field_data(info, s);
  const render::VtkArrayInfo* id = find_array(info, "point", "id");
  const render::VtkArrayInfo* group = find_array(info, "point", "group");
  const render::VtkArrayInfo* velocity = find_array(info, "point", "velocity");
  ASSERT_TRUE(id && group && velocity);
  for (std::size_t i = 0; i < 300; ++i) {
    EXPECT_EQ(id->values[i], static_cast<double>(i));
    EXPECT_EQ(group->values[i], s.group[i]);
  }
  EXPECT_EQ(bits(velocity->values[3 * 20 + 2]), bits(s.vz[20]));  // tuple-major (vx, vy, vz)

  // What ParaView parses: appended raw data, 64-bit headers, Float64 points, the compressor.
  const std::string header = xml_header(p);
  EXPECT_NE(header.find("header_type=\"UInt64\""), std::string::npos) << header;
  EXPECT_NE(read_text(p).find("<AppendedData encoding=\"raw\">"), std::string::npos);
  EXPECT_NE(header.find("<Points>\n        <DataArray type=\"Float64\" Name=\"Points\" "
                        "NumberOfComponents=\"3\" format=\"appended\""),
            std::string::npos)
      << header;
  const char* compressor = compression == sim::VtkCompression::zlib  ? "vtkZLibDataCompressor"
                           : compression == sim::VtkCompression::lz4 ? "vtkLZ4DataCompressor"
                                                                     : nullptr;
  if (compressor)
    EXPECT_NE(header.find(std::string("compressor=\"") + compressor + "\""), std::string::npos)
        << header;
  else
    EXPECT_EQ(header.find("compressor="), std::string::npos) << header;
}

TEST_P(ExportRoundTrip, ParticleFileHasTheArraysParaViewShows) {
  const sim::Snapshot s = make_snapshot(300, 0.5, 2500);
  for (const sim::ParticleFormat format : kFormats) {
    const fs::path p = dir_ / (std::string("p") + render::particle_extension(format));
    SCOPED_TRACE(p.filename().string());
    render::write_particles(s, p, {GetParam(), format});
    expect_particle_file(p, s, format == sim::ParticleFormat::vtu ? "UnstructuredGrid" : "PolyData",
                         GetParam());
  }
}

TEST_P(ExportRoundTrip, GasReadsBackBitExactOnTheRightGrid) {
  const sim::Snapshot s = make_snapshot(20, 0.75, 3750);
  const fs::path p = dir_ / "g.vti";
  render::write_gas_vti(s, p, {GetParam()});
  expect_same_gas(render::read_gas_vti(p), s.gas);

  const render::VtkFileInfo info = render::inspect_vtk_file(p);
  EXPECT_EQ(info.data_type, "ImageData");
  EXPECT_EQ(info.dimensions[0], 2);
  EXPECT_EQ(info.dimensions[1], 16);
  EXPECT_EQ(info.dimensions[2], 101);
  EXPECT_EQ(info.cells, 1500);
  EXPECT_EQ(bits(info.spacing[0]), bits(s.box.lx));
  EXPECT_EQ(bits(info.spacing[1]), bits(s.gas.dy));
  EXPECT_EQ(bits(info.spacing[2]), bits(s.gas.dz));
  for (double o : info.origin) EXPECT_EQ(o, 0.0);
  ASSERT_EQ(info.arrays.size(), 4u + 7u);
  expect_arrays(info, "cell",
                {{"eps", "Float64", 1},
                 {"pressure", "Float64", 1},
                 {"gas_velocity", "Float64", 3},
                 {"drag", "Float64", 3}},
                1500);
  expect_field_data(info, s);
  // VTK's cell (j, k) is id j + 15 k; the x components are zero.
  const render::VtkArrayInfo* eps = find_array(info, "cell", "eps");
  const render::VtkArrayInfo* u = find_array(info, "cell", "gas_velocity");
  const render::VtkArrayInfo* drag = find_array(info, "cell", "drag");
  ASSERT_TRUE(eps && u && drag);
  EXPECT_EQ(bits(eps->values[7 + 15 * 42]), bits(0.4 + 0.5 * (7 + 4200.0) / 10015.0));
  for (std::size_t c = 0; c < 1500; ++c) {
    EXPECT_EQ(bits(u->values[3 * c]), bits(0.0)) << c;
    EXPECT_EQ(bits(drag->values[3 * c]), bits(0.0)) << c;
    EXPECT_EQ(bits(u->values[3 * c + 2]), bits(s.gas.uz[c])) << c;
  }
}

INSTANTIATE_TEST_SUITE_P(ExportCompressions, ExportRoundTrip,
                         ::testing::Values(sim::VtkCompression::none, sim::VtkCompression::zlib,
                                           sim::VtkCompression::lz4),
                         compression_name);

class ExportFiles : public ExportTest {};

TEST_F(ExportFiles, CompressionMakesFilesSmaller) {
  const sim::Snapshot s = make_snapshot(2000, 1.0, 1);
  std::uintmax_t size[3];
  const char* names[3] = {"p0.vtp", "p1.vtp", "p2.vtp"};
  for (int c = 0; c < 3; ++c) {
    const fs::path p = dir_ / names[c];
    render::write_particles_vtp(s, p, {static_cast<sim::VtkCompression>(c)});
    size[c] = fs::file_size(p);
  }
  // Raw: 2000 x (24 points + 8 id + 4 group + 8 radius + 72 vectors + 16 vertex cells) bytes.
  EXPECT_GT(size[0], 2000u * 132u);
  EXPECT_LT(size[0], 2000u * 132u + 8000u);  // + the XML header and the block headers
  EXPECT_LT(size[1], size[0]);               // zlib
  EXPECT_LT(size[2], size[0]);               // lz4
}

TEST_F(ExportFiles, NoParticlesRoundTrips) {
  const sim::Snapshot s = make_snapshot(0, 0.125, 10, false);
  const fs::path p = dir_ / "empty.vtp";
  render::write_particles_vtp(s, p, {});
  const auto back = render::read_particles_snapshot(p);
  EXPECT_EQ(back->size(), 0u);
  EXPECT_EQ(back->time, 0.125);
  EXPECT_EQ(back->step, 10);
  EXPECT_EQ(render::inspect_vtk_file(p).points, 0);
}

// --- .pvd series ---

class ExportPvd : public ExportTest {};

TEST_F(ExportPvd, ListsEveryFileInOrderWithItsTime) {
  const std::vector<double> times = {0.0, 0.1 + 0.2, 1.0 / 3.0, 0.5 + 1e-16 * 3, 2.0 / 3.0 * 1e3};
  render::VtkExporter exporter(dir_ / "vtk", {});
  for (std::size_t i = 0; i < times.size(); ++i)
    exporter.write(make_snapshot(50, times[i], static_cast<std::int64_t>(i)));
  EXPECT_EQ(exporter.count(), times.size());

  for (const std::string series : {"particles", "gas"}) {
    const fs::path pvd = dir_ / "vtk" / (series + ".pvd");
    const std::vector<render::PvdEntry> entries = render::PvdSeries::read(pvd);
    ASSERT_EQ(entries.size(), times.size()) << series;
    for (std::size_t i = 0; i < times.size(); ++i) {
      EXPECT_EQ(bits(entries[i].time), bits(times[i])) << series << " " << i;  // round-trips
      char name[64];
      std::snprintf(name, sizeof name, "%s_%06zu.%s", series.c_str(), i,
                    series == "gas" ? "vti" : "vtu");
      EXPECT_EQ(entries[i].file, name);  // relative to the .pvd's folder
      ASSERT_TRUE(fs::is_regular_file(pvd.parent_path() / entries[i].file)) << entries[i].file;
    }
  }
  for (std::size_t i = 0; i < times.size(); ++i) {
    const auto back = render::read_particles_snapshot(
        dir_ / "vtk" / render::PvdSeries::read(dir_ / "vtk" / "particles.pvd")[i].file);
    EXPECT_EQ(bits(back->time_since_gas_on), bits(times[i]));  // the .pvd's clock
    EXPECT_EQ(bits(back->time), bits(times[i] + 0.25));        // the pour's
    EXPECT_EQ(back->step, static_cast<std::int64_t>(i));
  }

  // The text itself, strictly: declaration, the VTKFile element ParaView expects, one DataSet a
  // line, nothing after the root; no temporary files left.
  const std::string text = read_text(dir_ / "vtk" / "particles.pvd");
  EXPECT_EQ(text.rfind("<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"1.0\" "
                       "byte_order=\"LittleEndian\" header_type=\"UInt64\">\n  <Collection>\n",
                       0),
            0u)
      << text;
  EXPECT_NE(text.find("    <DataSet timestep=\"0.30000000000000004\" group=\"\" part=\"0\" "
                      "file=\"particles_000001.vtu\"/>\n"),
            std::string::npos)
      << text;
  const std::string tail = "  </Collection>\n</VTKFile>\n";
  ASSERT_GE(text.size(), tail.size());
  EXPECT_EQ(text.substr(text.size() - tail.size()), tail);
  for (const auto& f : fs::directory_iterator(dir_ / "vtk"))
    EXPECT_NE(f.path().extension(), ".tmp") << f.path();
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_ / "vtk"), fs::directory_iterator{}),
            2 * static_cast<long>(times.size()) + 2 + 2);  // + column.vtp, open_in_paraview.py
}

TEST_F(ExportPvd, SeriesRoundTripsTimesAndEscapesNames) {
  const fs::path pvd = dir_ / "s.pvd";
  render::PvdSeries series(pvd);
  const std::vector<render::PvdEntry> want = {{1e-300, "sub/a.vtp"},
                                              {1.0 / 3.0, "a&b <c> \"d\" 'e'.vtp"},
                                              {-0.0, "x.vtp"},
                                              {123456789.123456789, "y.vtp"}};
  for (const auto& e : want) series.add(e.time, e.file);
  ASSERT_EQ(series.entries().size(), want.size());
  const std::vector<render::PvdEntry> got = render::PvdSeries::read(pvd);
  ASSERT_EQ(got.size(), want.size());
  for (std::size_t i = 0; i < want.size(); ++i) {
    EXPECT_EQ(bits(got[i].time), bits(want[i].time)) << i;
    EXPECT_EQ(got[i].file, want[i].file) << i;
    EXPECT_EQ(series.entries()[i].file, want[i].file) << i;
  }
  EXPECT_NE(read_text(pvd).find("file=\"a&amp;b &lt;c&gt; &quot;d&quot; &apos;e&apos;.vtp\""),
            std::string::npos);
  EXPECT_THROW(series.add(std::nan(""), "z.vtp"), std::invalid_argument);
  EXPECT_EQ(series.entries().size(), want.size());
  EXPECT_EQ(render::PvdSeries::read(pvd).size(), want.size());
}

TEST_F(ExportPvd, MalformedFilesThrowWithThePath) {
  render::PvdSeries series(dir_ / "good.pvd");
  series.add(0.5, "a.vtp");
  series.add(1.5, "b.vtp");
  const std::string good = read_text(dir_ / "good.pvd");
  const auto with = [&](const std::string& name, const std::string& text) {
    const fs::path p = dir_ / name;
    std::ofstream(p, std::ios::binary) << text;
    return p;
  };
  const auto replaced = [&](const std::string& from, const std::string& to) {
    std::string t = good;
    t.replace(t.find(from), from.size(), to);
    return t;
  };
  const std::vector<fs::path> bad = {
      with("truncated.pvd", good.substr(0, good.size() / 2)),
      with("no_root_end.pvd", good.substr(0, good.find("</VTKFile>"))),
      with("empty.pvd", ""),
      with("not_xml.pvd", "timestep,file\n0.5,a.vtp\n"),
      with("wrong_type.pvd", replaced("type=\"Collection\"", "type=\"PolyData\"")),
      with("bad_time.pvd", replaced("timestep=\"1.5\"", "timestep=\"1.5s\"")),
      with("no_time.pvd", replaced("timestep=\"1.5\"", "")),
      with("no_file.pvd", replaced("file=\"b.vtp\"", "")),
      with("bad_child.pvd", replaced("<DataSet timestep=\"1.5\"", "<Data timestep=\"1.5\"")),
      dir_ / "missing.pvd",
  };
  for (const fs::path& p : bad) {
    SCOPED_TRACE(p.filename().string());
    expect_error_naming([&] { render::PvdSeries::read(p); }, p);
  }
  EXPECT_EQ(render::PvdSeries::read(dir_ / "good.pvd").size(), 2u);
}

TEST_F(ExportPvd, SnapshotsWithoutGasMakeNoGasSeries) {
  render::VtkExporter exporter(dir_ / "out", {sim::VtkCompression::lz4});
  exporter.write(make_snapshot(10, 0.0, 0, false));
  exporter.write(make_snapshot(10, 0.1, 1, false));
  EXPECT_EQ(render::PvdSeries::read(dir_ / "out" / "particles.pvd").size(), 2u);
  EXPECT_FALSE(fs::exists(dir_ / "out" / "gas.pvd"));
  EXPECT_FALSE(fs::exists(dir_ / "out" / "gas_000000.vti"));
}

// --- .vtu pieces (a .pvtu's parts, later) ---

class ExportPieces : public ExportTest {};

TEST_F(ExportPieces, APieceHoldsItsRangeAndTheWholeSnapshotsFieldData) {
  const sim::Snapshot s = make_snapshot(300, 0.5, 2500);
  const fs::path p = dir_ / "piece.vtu";
  render::write_particles_vtu_piece(s, 100, 250, p, {});
  const auto back = render::read_particles_snapshot(p);
  ASSERT_EQ(back->size(), 150u);
  for (std::size_t i = 0; i < 150; ++i) {
    EXPECT_EQ(bits(back->x[i]), bits(s.x[100 + i])) << i;
    EXPECT_EQ(bits(back->wz[i]), bits(s.wz[100 + i])) << i;
    EXPECT_EQ(back->group[i], s.group[100 + i]) << i;
  }
  EXPECT_EQ(back->step, s.step);
  EXPECT_EQ(bits(back->box.ly), bits(s.box.ly));
  const render::VtkFileInfo info = render::inspect_vtk_file(p);
  const render::VtkArrayInfo* id = find_array(info, "point", "id");
  ASSERT_NE(id, nullptr);
  EXPECT_EQ(id->values.front(), 100.0);  // the ids of the whole snapshot
  EXPECT_EQ(id->values.back(), 249.0);

  render::write_particles_vtu_piece(s, 300, 300, dir_ / "none.vtu", {});  // an empty piece
  EXPECT_EQ(render::read_particles_snapshot(dir_ / "none.vtu")->size(), 0u);
  EXPECT_THROW(render::write_particles_vtu_piece(s, 200, 301, dir_ / "bad.vtu", {}),
               std::invalid_argument);
  EXPECT_THROW(render::write_particles_vtu_piece(s, 201, 200, dir_ / "bad.vtu", {}),
               std::invalid_argument);
  EXPECT_FALSE(fs::exists(dir_ / "bad.vtu"));
}

// --- Times: step * dt, not the running sum ---

TEST_F(ExportPvd, TimesAreStepTimesDtWithoutTheSummationDrift) {
  const double dt = 2e-4;  // the paper's step
  render::VtkExporter exporter(dir_ / "vtk", {sim::VtkCompression::none});
  double time = 0;  // as sim::step accumulates it
  int drifted = 0;
  std::vector<std::int64_t> steps;
  for (std::int64_t k = 0; k <= 8000; ++k) {
    if (k % 400 == 0) {
      sim::Snapshot s = make_snapshot(5, time, k, k >= 4000);
      s.dt = dt;
      s.time = time;  // the running sum
      // As take_snapshot makes it ((step - gas-on step) * dt; here the gas went on at step 0).
      if (k >= 4000) s.time_since_gas_on = static_cast<double>(k) * dt;
      exporter.write(s);
      steps.push_back(k);
      drifted += time != static_cast<double>(k) * dt ? 1 : 0;
    }
    time += dt;
  }
  EXPECT_GT(drifted, 0) << "the running sum happens to be exact: the test shows nothing";

  const auto format = [](double t) {
    char buf[64];
    const auto r = std::to_chars(buf, buf + sizeof buf, t);
    return std::string(buf, r.ptr);
  };
  const std::string text = read_text(dir_ / "vtk" / "particles.pvd");
  const auto entries = render::PvdSeries::read(dir_ / "vtk" / "particles.pvd");
  ASSERT_EQ(entries.size(), steps.size());
  for (std::size_t i = 0; i < steps.size(); ++i) {
    const double want = static_cast<double>(steps[i]) * dt;
    EXPECT_NE(text.find("timestep=\"" + format(want) + "\""), std::string::npos)
        << "step " << steps[i] << ": no timestep=\"" << format(want) << "\" in\n"
        << text;
    EXPECT_EQ(bits(entries[i].time), bits(want)) << steps[i];
    // The field data agrees with the .pvd.
    const auto back = render::read_particles_snapshot(dir_ / "vtk" / entries[i].file);
    EXPECT_EQ(bits(back->time), bits(want)) << steps[i];
  }
  EXPECT_EQ(text.find("1.5199999999998"), std::string::npos) << text;
  EXPECT_NE(text.find("timestep=\"1.52\""), std::string::npos) << text;  // step 7600
  for (const auto& e : render::PvdSeries::read(dir_ / "vtk" / "gas.pvd"))
    EXPECT_EQ(bits(e.time), bits(std::round(e.time / dt) * dt)) << e.file;
}

}  // namespace
