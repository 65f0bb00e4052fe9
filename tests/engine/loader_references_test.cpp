// Files that a scene file names (glTF buffers and images, OBJ mtllib and map_Kd, JSON meshes,
// textures, height maps and sky faces): each failure gives its true reason with the resolved path:
// not found, not a regular file (and which kind), or a path that escapes the folder.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <cstring>

#include "loader_test_util.h"

namespace kdtrace {
namespace {

using testing::base64;
using testing::loadErrorMessage;
using testing::ScratchDir;

/// A one-triangle glTF file whose buffer is at `bufferUri` (a data URI when empty) and, when
/// `imageUri` is given, whose material's base colour texture is that image.
std::string gltfNaming(const std::string& bufferUri, const std::string& imageUri = "") {
  std::vector<unsigned char> bytes(44, 0);
  const float p[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  std::memcpy(bytes.data(), p, sizeof p);
  const std::uint16_t idx[3] = {0, 1, 2};
  std::memcpy(bytes.data() + 36, idx, sizeof idx);
  const std::string uri =
      bufferUri.empty() ? "data:application/octet-stream;base64," + base64(bytes) : bufferUri;
  std::string s =
      R"({"asset": {"version": "2.0"}, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0}],
    "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1)";
  s += imageUri.empty() ? "" : R"(, "material": 0)";
  s += R"(}]}], "buffers": [{"byteLength": 44, "uri": ")" + uri + R"("}],
    "bufferViews": [{"buffer": 0, "byteLength": 36}, {"buffer": 0, "byteOffset": 36, "byteLength": 6}],
    "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"},
                  {"bufferView": 1, "componentType": 5123, "count": 3, "type": "SCALAR"}])";
  if (!imageUri.empty())
    s += R"(, "materials": [{"pbrMetallicRoughness": {"baseColorTexture": {"index": 0}}}],
      "textures": [{"source": 0}], "images": [{"uri": ")" +
         imageUri + R"("}])";
  return s + "}";
}

const std::string kTriangleObj = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";

TEST(LoaderReferences, MissingSceneFileIsReportedAsNotFound) {
  ScratchDir dir;
  const auto file = dir.path() / "absent.gltf";
  EXPECT_EQ(loadErrorMessage(file), file.string() + ": not found");
}

TEST(LoaderReferences, FolderGivenAsSceneSaysItIsADirectory) {
  ScratchDir dir;
  std::filesystem::create_directories(dir.path() / "model.obj");
  const auto file = dir.path() / "model.obj";
  EXPECT_EQ(loadErrorMessage(file), file.string() + ": is a directory, not a regular file");
}

TEST(LoaderGltf, MissingBufferFileIsReportedAsNotFound) {
  ScratchDir dir;
  const auto file = dir.write("box.gltf", gltfNaming("./box0.bin"));
  EXPECT_EQ(loadErrorMessage(file), file.string() +
                                        R"(: buffers[0].uri "./box0.bin": not found: )" +
                                        (dir.path() / "box0.bin").string());
}

TEST(LoaderGltf, BufferThatIsAFolderSaysItIsADirectory) {
  ScratchDir dir;
  std::filesystem::create_directories(dir.path() / "data.bin");
  const auto file = dir.write("box.gltf", gltfNaming("data.bin"));
  EXPECT_EQ(loadErrorMessage(file), file.string() +
                                        R"(: buffers[0].uri "data.bin": is a directory, not a )"
                                        "regular file: " +
                                        (dir.path() / "data.bin").string());
}

TEST(LoaderGltf, BufferEscapingTheFolderSaysSo) {
  ScratchDir dir;
  dir.write("secret.bin", std::string(44, '\0'));
  const auto file = dir.write("sub/box.gltf", gltfNaming("../secret.bin"));
  EXPECT_EQ(loadErrorMessage(file), file.string() +
                                        R"(: buffers[0].uri "../secret.bin" escapes )"
                                        "the folder " +
                                        (dir.path() / "sub").string() + ": refused");
}

TEST(LoaderGltf, BufferLinkLeadingOutOfTheFolderSaysSo) {
  ScratchDir dir;
  dir.write("secret.bin", std::string(44, '\0'));
  const auto file = dir.write("sub/box.gltf", gltfNaming("link.bin"));
  std::filesystem::create_symlink(dir.path() / "secret.bin", dir.path() / "sub/link.bin");
  EXPECT_EQ(loadErrorMessage(file), file.string() +
                                        R"(: buffers[0].uri "link.bin" escapes the )"
                                        "folder " +
                                        (dir.path() / "sub").string() +
                                        " through a symbolic link: refused");
}

TEST(LoaderGltf, MissingImageFileIsReportedAsNotFound) {
  ScratchDir dir;
  const auto file = dir.write("tex.gltf", gltfNaming("", "wood%20grain.png"));
  EXPECT_EQ(loadErrorMessage(file), file.string() +
                                        R"(: images[0].uri "wood grain.png": not found: )" +
                                        (dir.path() / "wood grain.png").string());
}

TEST(LoaderGltf, ImageThatIsAPipeSaysItIsAFifo) {
  ScratchDir dir;
  ASSERT_EQ(::mkfifo((dir.path() / "pipe.png").c_str(), 0600), 0);
  const auto file = dir.write("tex.gltf", gltfNaming("", "pipe.png"));
  EXPECT_EQ(loadErrorMessage(file), file.string() +
                                        R"(: images[0].uri "pipe.png": is a named pipe (FIFO), )"
                                        "not a regular file: " +
                                        (dir.path() / "pipe.png").string());
}

TEST(LoaderGltf, ImageWithAUriSchemeIsRefused) {
  ScratchDir dir;
  const auto file = dir.write("tex.gltf", gltfNaming("", "http://example.com/a.png"));
  EXPECT_EQ(loadErrorMessage(file),
            file.string() + R"(: images[0].uri: "http://example.com/a.png" has a URI scheme; )"
                            "only data: URIs and relative paths are read: refused");
}

TEST(LoaderObj, MissingMtlFileIsReportedAsNotFound) {
  ScratchDir dir;
  const auto file = dir.write("m.obj", "mtllib gone.mtl\n" + kTriangleObj);
  EXPECT_EQ(loadErrorMessage(file), file.string() + R"(: line 1: mtllib "gone.mtl": not found: )" +
                                        (dir.path() / "gone.mtl").string());
}

TEST(LoaderObj, MtlEscapingTheFolderSaysSo) {
  ScratchDir dir;
  dir.write("up.mtl", "newmtl red\nKd 1 0 0\n");
  const auto file = dir.write("in/m.obj", "mtllib ../up.mtl\n" + kTriangleObj);
  EXPECT_EQ(loadErrorMessage(file), file.string() +
                                        R"(: line 1: mtllib "../up.mtl" escapes the )"
                                        "folder " +
                                        (dir.path() / "in").string() + ": refused");
}

TEST(LoaderObj, MissingTextureIsReportedAsNotFound) {
  ScratchDir dir;
  dir.write("m.mtl", "newmtl red\nKd 1 0 0\nmap_Kd wood.ppm\n");
  const auto file = dir.write("m.obj", "mtllib m.mtl\nusemtl red\n" + kTriangleObj);
  EXPECT_EQ(loadErrorMessage(file), file.string() +
                                        R"(: material "red" map_Kd "wood.ppm": not )"
                                        "found: " +
                                        (dir.path() / "wood.ppm").string());
}

TEST(LoaderObj, TexturePathWithWindowsSeparatorsIsFound) {
  ScratchDir dir;
  dir.write("maps/wood.ppm", "P3\n1 1\n255\n255 0 0\n");
  dir.write("m.mtl", "newmtl red\nKd 1 0 0\nmap_Kd .\\maps\\wood.ppm\n");
  const auto file = dir.write("m.obj", "mtllib m.mtl\nusemtl red\n" + kTriangleObj);
  const Scene scene = loadScene(file);
  EXPECT_EQ(scene.textures.size(), 1u);
}

TEST(LoaderJson, MissingMeshFileIsReportedAsNotFound) {
  ScratchDir dir;
  const auto file = dir.write("s.json", R"({"objects": [{"mesh": "gone.obj"}]})");
  EXPECT_EQ(loadErrorMessage(file), file.string() + R"(: objects[0].mesh "gone.obj": not found: )" +
                                        (dir.path() / "gone.obj").string());
}

TEST(LoaderJson, TextureThatIsAFolderSaysItIsADirectory) {
  ScratchDir dir;
  std::filesystem::create_directories(dir.path() / "tex.png");
  const auto file = dir.write("s.json", R"({"materials": {"m": {"diffuse_texture": "tex.png"}},
      "objects": [{"shape": "sphere", "material": "m"}]})");
  EXPECT_EQ(loadErrorMessage(file),
            file.string() +
                R"(: materials.m.diffuse_texture "tex.png": is a directory, not a )"
                "regular file: " +
                (dir.path() / "tex.png").string());
}

TEST(LoaderJson, MissingHeightMapIsReportedAsNotFound) {
  ScratchDir dir;
  const auto file = dir.write("s.json", R"({"objects": [{"terrain": {"heightmap": "h.png"}}]})");
  EXPECT_EQ(loadErrorMessage(file), file.string() +
                                        R"(: objects[0].terrain.heightmap "h.png": not found: )" +
                                        (dir.path() / "h.png").string());
}

TEST(LoaderJson, MissingSkyImageIsReportedAsNotFound) {
  ScratchDir dir;
  const auto file = dir.write("s.json", R"({"sky": {"type": "equirect", "image": "sky.hdr"},
      "objects": [{"shape": "sphere"}]})");
  EXPECT_EQ(loadErrorMessage(file), file.string() + R"(: sky.image "sky.hdr": not found: )" +
                                        (dir.path() / "sky.hdr").string());
}

TEST(LoaderJson, DanglingLinkToAMeshSaysSo) {
  ScratchDir dir;
  std::filesystem::create_symlink(dir.path() / "nowhere.obj", dir.path() / "m.obj");
  const auto file = dir.write("s.json", R"({"objects": [{"mesh": "m.obj"}]})");
  EXPECT_EQ(loadErrorMessage(file),
            file.string() + R"(: objects[0].mesh "m.obj": not found (a dangling symbolic link): )" +
                (dir.path() / "m.obj").string());
}

}  // namespace
}  // namespace kdtrace
