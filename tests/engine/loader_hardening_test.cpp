// Files from anywhere: a loader must refuse, with an InputError naming the file, every reference
// that leaves the folder of the file that makes it (glTF buffers and images, OBJ mtllib and
// map_Kd), every range that leaves its buffer, every non-finite vertex and every absurd size, and
// it must never hang on a file that is not a regular file. A JSON scene's own mesh and texture
// paths are the user's to choose and may point anywhere (docs/reliability.md).
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstring>
#include <limits>
#include <thread>

#include "loader_test_util.h"

namespace kdtrace {
namespace {

using testing::base64;
using testing::expectInputError;
using testing::ScratchDir;

/// 36 bytes of float positions (the given three vertices), then uint16 indices 0 1 2 and padding.
std::vector<unsigned char> triangleBytes(const float (&p)[9]) {
  std::vector<unsigned char> b(44, 0);
  std::memcpy(b.data(), p, sizeof p);
  const std::uint16_t idx[3] = {0, 1, 2};
  std::memcpy(b.data() + 36, idx, sizeof idx);
  return b;
}

std::string dataUri(const std::vector<unsigned char>& bytes) {
  return "data:application/octet-stream;base64," + base64(bytes);
}

struct GltfParts {
  std::string bufferUri = dataUri(triangleBytes({0, 0, 0, 1, 0, 0, 0, 1, 0}));
  std::string byteLength = "44";
  std::string positions = R"("componentType": 5126, "count": 3, "type": "VEC3")";
  std::string indices = R"("componentType": 5123, "count": 3, "type": "SCALAR")";
  std::string material;  ///< e.g. `, "material": 0`
  std::string extra;     ///< more top-level members, each with a leading comma
};

std::string gltf(const GltfParts& p) {
  return R"({"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}],
    "nodes": [{"mesh": 0}],
    "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1)" +
         p.material + R"(}]}],
    "buffers": [{"byteLength": )" +
         p.byteLength + R"(, "uri": ")" + p.bufferUri + R"("}],
    "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 36},
                    {"buffer": 0, "byteOffset": 36, "byteLength": 6}],
    "accessors": [{"bufferView": 0, )" +
         p.positions + R"(}, {"bufferView": 1, )" + p.indices + "}]" + p.extra + "}";
}

/// A textured material whose base colour is images[0] at `imageUri`.
GltfParts withImage(const std::string& imageUri) {
  GltfParts p;
  p.material = R"(, "material": 0)";
  p.extra = R"(, "materials": [{"pbrMetallicRoughness": {"baseColorTexture": {"index": 0}}}],
    "textures": [{"source": 0}], "images": [{"uri": ")" +
            imageUri + R"("}])";
  return p;
}

TEST(LoaderHardening, GltfBufferUriClimbingOutOfItsFolderIsRefused) {
  ScratchDir dir;
  dir.write("secret.bin", std::string(44, '\0'));
  GltfParts p;
  p.bufferUri = "../../etc/hostname";
  expectInputError(dir.write("a/b/climb.gltf", gltf(p)), {"../../etc/hostname", "escapes"});
  p.bufferUri = "../../secret.bin";  // exists, and is still outside a/b/
  expectInputError(dir.write("a/b/climb2.gltf", gltf(p)), {"secret.bin", "escapes"});
}

TEST(LoaderHardening, GltfAbsoluteBufferUriIsRefused) {
  ScratchDir dir;
  const auto target = dir.write("abs.bin", std::string(44, '\0'));
  GltfParts p;
  p.bufferUri = target.string();
  expectInputError(dir.write("abs.gltf", gltf(p)), {"absolute"});
  p.bufferUri = "file://" + target.string();
  expectInputError(dir.write("abs_file.gltf", gltf(p)), {});
}

TEST(LoaderHardening, GltfImageUriOutsideItsFolderIsRefused) {
  ScratchDir dir;
  dir.write("outside.ppm", "P3\n1 1\n255\n255 0 0\n");
  expectInputError(dir.write("sub/img.gltf", gltf(withImage("../outside.ppm"))), {"outside.ppm"});
}

TEST(LoaderHardening, GltfBufferLongerThanItsDataIsRefused) {
  ScratchDir dir;
  for (const char* length : {"45", "1099511627776", "-1", "1e300"}) {
    GltfParts p;
    p.byteLength = length;
    SCOPED_TRACE(std::string("byteLength ") + length);
    expectInputError(dir.write(std::string("len") + length + ".gltf", gltf(p)), {});
  }
}

TEST(LoaderHardening, GltfOversizeExternalBufferIsRefusedWithoutReadingIt) {
  ScratchDir dir;
  // A sparse 600 MiB file: over the guard's 512 MiB cap, yet it takes no disk space.
  const auto big = dir.path() / "big.bin";
  { std::ofstream(big, std::ios::binary) << 'x'; }
  std::filesystem::resize_file(big, std::uintmax_t(600) << 20);
  GltfParts p;
  p.bufferUri = "big.bin";
  p.byteLength = std::to_string(std::uintmax_t(600) << 20);
  const auto start = std::chrono::steady_clock::now();
  expectInputError(dir.write("big.gltf", gltf(p)), {"big.bin"});
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 2.0);
}

TEST(LoaderHardening, GltfAccessorRangesBeyondTheirViewAreRefused) {
  ScratchDir dir;
  const std::vector<std::string> positions = {
      R"("componentType": 5126, "count": 4, "type": "VEC3")",
      R"("componentType": 5126, "count": 4294967295, "type": "VEC3")",
      R"("componentType": 5126, "count": 3, "type": "VEC3", "byteOffset": 4)",
      R"("componentType": 5126, "count": 3, "type": "VEC3", "byteOffset": 18446744073709551600)",
      R"("componentType": 5126, "count": -3, "type": "VEC3")"};
  for (std::size_t i = 0; i < positions.size(); ++i) {
    GltfParts p;
    p.positions = positions[i];
    SCOPED_TRACE(positions[i]);
    expectInputError(dir.write("range" + std::to_string(i) + ".gltf", gltf(p)), {});
  }
  GltfParts p;
  p.indices = R"("componentType": 5123, "count": 7, "type": "SCALAR")";
  expectInputError(dir.write("indices.gltf", gltf(p)), {});
}

TEST(LoaderHardening, GltfWrongComponentTypesAreRefused) {
  ScratchDir dir;
  const std::vector<std::pair<std::string, std::string>> cases = {
      {R"("componentType": 5121, "count": 3, "type": "VEC3")", ""},    // uint8 positions
      {R"("componentType": 5126, "count": 3, "type": "VEC2")", ""},    // 2-D positions
      {R"("componentType": 1234, "count": 3, "type": "VEC3")", ""},    // no such type
      {"", R"("componentType": 5126, "count": 3, "type": "SCALAR")"},  // float indices
      {"", R"("componentType": 5123, "count": 3, "type": "VEC3")"}};   // vector indices
  for (std::size_t i = 0; i < cases.size(); ++i) {
    GltfParts p;
    if (!cases[i].first.empty()) p.positions = cases[i].first;
    if (!cases[i].second.empty()) p.indices = cases[i].second;
    SCOPED_TRACE(cases[i].first + cases[i].second);
    expectInputError(dir.write("type" + std::to_string(i) + ".gltf", gltf(p)), {});
  }
}

TEST(LoaderHardening, GltfNonFiniteVerticesAreRefused) {
  ScratchDir dir;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  for (const float bad : {nan, inf, -inf}) {
    GltfParts p;
    p.bufferUri = dataUri(triangleBytes({0, 0, 0, 1, 0, 0, 0, bad, 0}));
    SCOPED_TRACE(bad);
    expectInputError(dir.write("nan.gltf", gltf(p)), {"finite"});
  }
}

TEST(LoaderHardening, GltfHugeEmbeddedImageIsRefused) {
  ScratchDir dir;
  // A PNG whose header claims 60000 x 60000 RGBA (13 GiB decoded), with no real pixel data.
  std::vector<unsigned char> png = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  const unsigned char ihdr[] = {0, 0,    0,    13, 'I', 'H', 'D', 'R', 0, 0, 0xEA, 0x60, 0,
                                0, 0xEA, 0x60, 8,  6,   0,   0,   0,   0, 0, 0,    0};
  const unsigned char tail[] = {0, 0, 0, 0, 'I', 'E', 'N', 'D', 0xAE, 0x42, 0x60, 0x82};
  png.insert(png.end(), std::begin(ihdr), std::end(ihdr));
  png.insert(png.end(), std::begin(tail), std::end(tail));
  GltfParts p = withImage("data:image/png;base64," + base64(png));
  expectInputError(dir.write("hugeimage.gltf", gltf(p)), {"images[0]"});
}

TEST(LoaderHardening, HugeTextureImageIsRefusedFromItsHeader) {
  ScratchDir dir;
  dir.write("huge.ppm", "P6\n100000 100000\n255\n");
  const auto scene =
      dir.write("scene.json", R"({"materials": {"m": {"diffuse_texture": "huge.ppm"}},
    "objects": [{"shape": "plane", "material": "m"}]})");
  expectInputError(scene, {"huge.ppm"});
}

TEST(LoaderHardening, ObjNonFiniteVerticesAreRefused) {
  ScratchDir dir;
  for (const char* bad : {"nan", "-inf", "1e39", "0x1p200", "1.0.0", "NaN(123)"}) {
    SCOPED_TRACE(bad);
    const auto obj =
        dir.write("bad.obj", std::string("v 0 0 0\nv 1 0 0\nv 0 ") + bad + " 0\nf 1 2 3\n");
    expectInputError(obj, {"finite", bad});
  }
}

TEST(LoaderHardening, ObjMtllibOutsideItsFolderIsRefused) {
  ScratchDir dir;
  dir.write("outside.mtl", "newmtl red\nKd 1 0 0\n");
  const std::string tri = "v 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl red\nf 1 2 3\n";
  expectInputError(dir.write("sub/climb.obj", "mtllib ../outside.mtl\n" + tri),
                   {"../outside.mtl", "escapes"});
  expectInputError(
      dir.write("sub/absolute.obj", "mtllib " + (dir.path() / "outside.mtl").string() + "\n" + tri),
      {"outside.mtl"});
}

TEST(LoaderHardening, ObjMapKdOutsideItsFolderIsRefused) {
  ScratchDir dir;
  const auto texture = dir.write("tex.ppm", "P3\n1 1\n255\n255 0 0\n");
  const std::string tri = "mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl red\nf 1 2 3\n";
  dir.write("sub/m.mtl", "newmtl red\nKd 1 0 0\nmap_Kd ../tex.ppm\n");
  expectInputError(dir.write("sub/climb.obj", tri), {"../tex.ppm", "escapes"});
  dir.write("abs/m.mtl", "newmtl red\nKd 1 0 0\nmap_Kd " + texture.string() + "\n");
  expectInputError(dir.write("abs/absolute.obj", tri), {"tex.ppm"});
}

TEST(LoaderHardening, ObjReferencesInsideItsFolderStillLoad) {
  ScratchDir dir;
  dir.write("sub/tex/t.ppm", "P3\n1 1\n255\n255 0 0\n");
  dir.write("sub/m.mtl", "newmtl red\nKd 1 0 0\nmap_Kd tex/t.ppm\n");
  const auto obj = dir.write("sub/ok.obj",
                             "mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\n"
                             "usemtl red\nf 1 2 3\n");
  const Scene scene = loadScene(obj);
  ASSERT_EQ(scene.meshes.size(), 1u);
  EXPECT_EQ(scene.textures.size(), 1u);
}

TEST(LoaderHardening, JsonSceneMayReferenceMeshesOutsideItsFolder) {
  ScratchDir dir;
  dir.write("meshes/tri.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  const auto scene = dir.write("scenes/s.json", R"({"objects": [{"mesh": "../meshes/tri.obj"}]})");
  EXPECT_EQ(loadScene(scene).meshes.size(), 1u);
}

/// Runs loadScene(file) in a child process: 0 loaded, 2 InputError, 1 any other exception, -1
/// still running after `seconds` (killed: a hang).
int loadInChild(const std::filesystem::path& file, double seconds) {
  const pid_t pid = fork();
  if (pid == 0) {
    int code = 0;
    try {
      loadScene(file);
    } catch (const InputError&) {
      code = 2;
    } catch (...) {
      code = 1;
    }
    _exit(code);
  }
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  int status = 0;
  while (std::chrono::steady_clock::now() < deadline) {
    if (waitpid(pid, &status, WNOHANG) == pid) return WIFEXITED(status) ? WEXITSTATUS(status) : 1;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  kill(pid, SIGKILL);
  waitpid(pid, &status, 0);
  return -1;
}

TEST(LoaderHardening, ReferencesToFifosAndFoldersFailInsteadOfHanging) {
  ScratchDir dir;
  ASSERT_EQ(mkfifo((dir.path() / "pipe.obj").c_str(), 0600), 0);
  ASSERT_EQ(mkfifo((dir.path() / "pipe.ppm").c_str(), 0600), 0);
  ASSERT_EQ(mkfifo((dir.path() / "pipe.mtl").c_str(), 0600), 0);
  ASSERT_EQ(mkfifo((dir.path() / "pipe.bin").c_str(), 0600), 0);
  std::filesystem::create_directories(dir.path() / "folder.obj");
  const std::string tri = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
  GltfParts fifoBuffer;
  fifoBuffer.bufferUri = "pipe.bin";
  const std::vector<std::filesystem::path> files = {
      dir.write("mesh_fifo.json", R"({"objects": [{"mesh": "pipe.obj"}]})"),
      dir.write("mesh_folder.json", R"({"objects": [{"mesh": "folder.obj"}]})"),
      dir.write("texture_fifo.json", R"({"materials": {"m": {"diffuse_texture": "pipe.ppm"}},
        "objects": [{"shape": "plane", "material": "m"}]})"),
      dir.write("mtllib_fifo.obj", "mtllib pipe.mtl\n" + tri),
      dir.write("buffer_fifo.gltf", gltf(fifoBuffer))};
  for (const auto& file : files)
    EXPECT_EQ(loadInChild(file, 5.0), 2) << file << " (-1: hung, 0: loaded, 1: other exception)";
}

}  // namespace
}  // namespace kdtrace
