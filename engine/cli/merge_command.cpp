// `kdtrace merge PARTS... -o OUT`: assembles the EXR parts of a split render (--tile / --crop, or
// kdtrace-mpi's) into one image. The parts hold exact floats, so the result equals a single render
// bit for bit; they must share one full size, not overlap, and cover the image.
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "commands.h"
#include "kdtrace/error.h"
#include "kdtrace/image_io.h"

namespace kdtrace::cli {
namespace {

struct MergeArgs {
  std::vector<std::string> parts;
  std::string output;
};

std::string rectText(const TileRect& r) {
  return std::to_string(r.x0) + "," + std::to_string(r.y0) + "," + std::to_string(r.x1) + "," +
         std::to_string(r.y1);
}

bool overlap(const TileRect& a, const TileRect& b) {
  return a.x0 < b.x1 && b.x0 < a.x1 && a.y0 < b.y1 && b.y0 < a.y1;
}

/// Same full size as the first part and no overlap with any earlier part.
void checkAgainstEarlier(const std::vector<ImagePart>& parts, const MergeArgs& args,
                         std::size_t i) {
  const ImagePart& p = parts[i];
  const ImagePart& first = parts[0];
  if (p.fullWidth != first.fullWidth || p.fullHeight != first.fullHeight)
    throw InputError(args.parts[i], "part of a " + std::to_string(p.fullWidth) + "x" +
                                        std::to_string(p.fullHeight) + " image, but " +
                                        args.parts[0] + " is of a " +
                                        std::to_string(first.fullWidth) + "x" +
                                        std::to_string(first.fullHeight) + " image");
  if (p.pixels.depth.empty() != first.pixels.depth.empty())
    throw InputError(args.parts[i], std::string("part ") +
                                        (p.pixels.depth.empty() ? "lacks" : "has") +
                                        " the AOV channels that " + args.parts[0] +
                                        (p.pixels.depth.empty() ? " has" : " lacks"));
  for (std::size_t j = 0; j < i; ++j)
    if (overlap(p.window, parts[j].window))
      throw InputError(args.parts[i], "its pixels " + rectText(p.window) + " overlap " +
                                          args.parts[j] + "'s " + rectText(parts[j].window));
}

/// With no overlap, the parts cover the image exactly when their areas add up to it.
void checkCoverage(const std::vector<ImagePart>& parts, int width, int height) {
  std::vector<bool> covered(std::size_t(width) * height, false);
  for (const ImagePart& p : parts)
    for (int y = p.window.y0; y < p.window.y1; ++y)
      for (int x = p.window.x0; x < p.window.x1; ++x) covered[std::size_t(y) * width + x] = true;
  for (std::size_t i = 0; i < covered.size(); ++i)
    if (!covered[i])
      throw InputError("merge", "the parts leave a gap: pixel " + std::to_string(i % width) + "," +
                                    std::to_string(i / width) + " of the " + std::to_string(width) +
                                    "x" + std::to_string(height) + " image is in no part");
}

void paste(const ImagePart& p, Image& image) {
  const bool aovs = !image.depth.empty();
  for (int y = p.window.y0; y < p.window.y1; ++y)
    for (int x = p.window.x0; x < p.window.x1; ++x) {
      const std::size_t from = std::size_t(y - p.window.y0) * p.pixels.width + (x - p.window.x0);
      const std::size_t to = std::size_t(y) * image.width + x;
      image.rgb[to] = p.pixels.rgb[from];
      if (!aovs) continue;
      image.depth[to] = p.pixels.depth[from];
      image.normal[to] = p.pixels.normal[from];
      image.primId[to] = p.pixels.primId[from];
      image.instanceId[to] = p.pixels.instanceId[from];
    }
}

void runMerge(const MergeArgs& args) {
  const std::filesystem::path out = args.output;
  if (out.extension() != ".png" && out.extension() != ".exr")
    throw InputError(out.string(), "output must end in .png or .exr");
  std::vector<ImagePart> parts;
  for (std::size_t i = 0; i < args.parts.size(); ++i) {
    parts.push_back(readImagePart(args.parts[i]));
    checkAgainstEarlier(parts, args, i);
  }
  Image image;
  image.width = parts[0].fullWidth;
  image.height = parts[0].fullHeight;
  checkCoverage(parts, image.width, image.height);
  const std::size_t pixels = std::size_t(image.width) * image.height;
  image.rgb.assign(pixels, glm::vec3(0.0f));
  if (!parts[0].pixels.depth.empty()) {
    image.depth.assign(pixels, 0.0f);
    image.normal.assign(pixels, glm::vec3(0.0f));
    image.primId.assign(pixels, 0u);
    image.instanceId.assign(pixels, 0u);
  }
  for (const ImagePart& p : parts) paste(p, image);
  writeImage(out, image);
  std::printf("wrote %s (%dx%d from %zu parts)\n", out.string().c_str(), image.width, image.height,
              parts.size());
}

}  // namespace

void addMergeCommand(CLI::App& app) {
  auto args = std::make_shared<MergeArgs>();
  CLI::App* cmd = app.add_subcommand(
      "merge", "Assemble the EXR parts of a split render (render --tile/--crop) into one image");
  cmd->add_option("parts", args->parts, "The EXR parts, in any order")->required();
  cmd->add_option("-o,--output", args->output, "Output image (.png or .exr)")->required();
  cmd->callback([args] { runMerge(*args); });
}

}  // namespace kdtrace::cli
