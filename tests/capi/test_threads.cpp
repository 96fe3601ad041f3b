// Independent handles used from several threads at once, and the per-thread error message (run under TSan by `make tsan`).
#include <linea/linea.h>

#include <gtest/gtest.h>

#include <condition_variable>
#include <cstdio>
#include <filesystem>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "capi/handle_hash.h"
#include "support/capi_surfaces.h"
#include "support/test_meshes.h"

namespace {

using linea::test::TestMesh;

constexpr int thread_count = 4;

// Lets the threads take turns at fixed points (C++17 has no std::barrier).
class Barrier {
 public:
  explicit Barrier(int count) : count_(count) {}
  void wait() {
    std::unique_lock<std::mutex> lock(mutex_);
    const int generation = generation_;
    if (++waiting_ == count_) {
      waiting_ = 0;
      ++generation_;
      cv_.notify_all();
    } else {
      cv_.wait(lock, [&] { return generation != generation_; });
    }
  }

 private:
  std::mutex mutex_;
  std::condition_variable cv_;
  int count_, waiting_ = 0, generation_ = 0;
};

// The whole life of one surface: create, crease, refine, a rib, refine again,
// limit points and curvature, a picture. Returns the hash of the result.
uint64_t work_on_own_surface(int index, const std::string& picture) {
  const TestMesh m = linea::test::grid(8, 6, [index](int i, int j) { return 0.01 * (index + 1) * i * j; });
  linea_surface s = linea::test::create(m);
  EXPECT_EQ(linea_surface_set_edge_sharpness(s, 10, 11, 1.5), LINEA_OK);
  EXPECT_EQ(linea_surface_refine(s, 2), LINEA_OK);
  const double section[] = {-0.3, 0, 0, 0, 0, 0.3, 0.3, 0, 0};
  const int32_t path[] = {29, 30, 31, 32};
  linea_sweep_params p;
  linea_sweep_params_init(&p);
  p.section_points = section;
  p.section_point_count = 3;
  p.directrix = path;
  p.directrix_count = 4;
  linea_edit edit = nullptr;
  EXPECT_EQ(linea_surface_insert_sweep(s, &p, &edit, nullptr), LINEA_OK) << linea_last_error_message();
  linea_edit_summary summary;
  summary.struct_size = sizeof(summary);
  EXPECT_EQ(linea_edit_get_summary(edit, &summary), LINEA_OK);
  EXPECT_GT(summary.added_vertex_count, 0u);
  linea_edit_release(edit);
  EXPECT_EQ(linea_surface_refine(s, 2), LINEA_OK);
  size_t nv = 0;
  EXPECT_EQ(linea_surface_level_counts(s, 2, &nv, nullptr, nullptr), LINEA_OK);
  std::vector<double> points(3 * nv), normals(3 * nv), k(nv), h(nv);
  EXPECT_EQ(linea_surface_limit_points(s, 2, points.data(), normals.data(), nv), LINEA_OK);
  EXPECT_EQ(linea_surface_limit_curvature(s, 2, k.data(), h.data(), nv), LINEA_OK);
  double position[3];
  EXPECT_EQ(linea_surface_limit_evaluate(s, 3, 0.25, 0.75, position, nullptr, nullptr, nullptr), LINEA_OK);
  linea_render_options o;
  linea_render_options_init(&o);
  o.width = 48;
  o.height = 32;
  o.field = LINEA_FIELD_MEAN;
  EXPECT_EQ(linea_surface_render_png(s, &o, picture.c_str()), LINEA_OK) << linea_last_error_message();
  linea::test::Hasher hash;
  hash.add(linea::test::surface_hash(s));
  hash.add(points);
  hash.add(normals);
  hash.add(k);
  hash.add(h);
  hash.add(position);
  linea_surface_release(s);
  return hash.value;
}

std::string picture_path(int index, const char* run) {
  return (std::filesystem::temp_directory_path() /
          ("linea-thread-" + std::to_string(index) + "-" + run + ".png"))
      .string();
}

std::string file_bytes(const std::string& path) {
  std::string bytes;
  if (FILE* f = std::fopen(path.c_str(), "rb")) {
    char buffer[4096];
    size_t n;
    while ((n = std::fread(buffer, 1, sizeof(buffer), f)) > 0) bytes.append(buffer, n);
    std::fclose(f);
  }
  return bytes;
}

TEST(Threads, IndependentSurfacesGiveTheSameResultsAsOneThread) {
  std::vector<uint64_t> alone(thread_count), together(thread_count);
  for (int i = 0; i < thread_count; ++i) alone[i] = work_on_own_surface(i, picture_path(i, "alone"));
  std::vector<std::thread> threads;
  for (int i = 0; i < thread_count; ++i)
    threads.emplace_back([&, i] { together[i] = work_on_own_surface(i, picture_path(i, "together")); });
  for (std::thread& t : threads) t.join();
  for (int i = 0; i < thread_count; ++i) {
    EXPECT_EQ(together[i], alone[i]) << "surface " << i;
    const std::string a = file_bytes(picture_path(i, "alone"));
    EXPECT_FALSE(a.empty());
    EXPECT_EQ(file_bytes(picture_path(i, "together")), a) << "picture " << i;
    std::filesystem::remove(picture_path(i, "alone"));
    std::filesystem::remove(picture_path(i, "together"));
  }
  // The surfaces differ from each other (different heights), so equal hashes are not trivial.
  EXPECT_NE(alone[0], alone[1]);
}

TEST(Threads, ErrorMessageStaysWithItsThread) {
  Barrier barrier(2);
  std::string a_first, a_after_b, b_first, b_after_a;
  std::thread a([&] {
    EXPECT_EQ(linea_surface_refine(nullptr, 1), LINEA_ERROR_INVALID_HANDLE);
    a_first = linea_last_error_message();
    barrier.wait();  // A has failed
    barrier.wait();  // B has failed
    a_after_b = linea_last_error_message();
  });
  std::thread b([&] {
    barrier.wait();
    linea_surface_options* none = nullptr;
    EXPECT_EQ(linea_surface_options_init(none), LINEA_ERROR_INVALID_ARGUMENT);
    b_first = linea_last_error_message();
    barrier.wait();
    b_after_a = linea_last_error_message();
  });
  a.join();
  b.join();
  EXPECT_NE(a_first.find("surface"), std::string::npos) << a_first;
  EXPECT_NE(b_first.find("options"), std::string::npos) << b_first;
  EXPECT_NE(a_first, b_first);
  EXPECT_EQ(a_after_b, a_first);  // B's failure is not seen by A
  EXPECT_EQ(b_after_a, b_first);
  // A thread that never failed sees no message at all.
  std::string fresh = "unset";
  std::thread([&] { fresh = linea_last_error_message(); }).join();
  EXPECT_EQ(fresh, "");
}

TEST(Threads, HandlesMadeAndReleasedConcurrentlyStayValid) {
  const TestMesh m = linea::test::cube();
  linea_surface shared_reader = linea::test::create(m);
  const uint64_t before = linea::test::surface_hash(shared_reader);
  std::vector<int> failures(thread_count, 0);
  std::vector<std::thread> threads;
  for (int t = 0; t < thread_count; ++t) {
    threads.emplace_back([&, t] {
      for (int round = 0; round < 40; ++round) {
        linea_surface s = nullptr, copy = nullptr;
        if (linea_surface_create(nullptr, m.positions.data(), m.vertex_count(), m.face_sizes.data(),
                                 m.face_sizes.size(), m.face_vertices.data(), m.face_vertices.size(),
                                 &s) != LINEA_OK)
          ++failures[t];
        if (linea_surface_clone(s, &copy) != LINEA_OK) ++failures[t];
        linea_surface_release(s);
        // A pointer that was never a handle is refused while other threads register and
        // release theirs. (A released address may be reused at once by another thread's
        // new surface, so released handles are tested single-threaded elsewhere.)
        double junk[8] = {};
        if (linea_surface_refine(reinterpret_cast<linea_surface>(junk), 1) != LINEA_ERROR_INVALID_HANDLE)
          ++failures[t];
        if (linea_surface_refine(copy, 1) != LINEA_OK) ++failures[t];
        linea_bspline b = nullptr;
        const double p[] = {0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0};
        if (linea_bspline_create(1, 1, 2, 2, nullptr, 0, nullptr, 0, p, nullptr, &b) != LINEA_OK) ++failures[t];
        if (linea_surface_refine(reinterpret_cast<linea_surface>(b), 1) != LINEA_ERROR_INVALID_HANDLE)
          ++failures[t];
        linea_bspline_release(b);
        linea_surface_release(copy);
      }
    });
  }
  for (std::thread& t : threads) t.join();
  for (int t = 0; t < thread_count; ++t) EXPECT_EQ(failures[t], 0) << "thread " << t;
  EXPECT_EQ(linea::test::surface_hash(shared_reader), before);
  linea_surface_release(shared_reader);
}

}  // namespace
