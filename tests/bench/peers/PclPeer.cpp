// PCL 1.13 peer for `plumb bench registration --peers pcl`: the same scan and pack clouds and
// FPFH descriptors as Plumb (written by the bench, see open3d_registration.py for the layout),
// registered with SampleConsensusPrerejective in every room, the best room by inlier fraction,
// then IterativeClosestPointWithNormals on the base clouds.
// Usage: bench_pcl_peer PACK_FOLDER SCAN_FOLDER [ITERATIONS]. Prints one JSON object.

#include <pcl/features/fpfh.h>
#include <pcl/point_types.h>
#include <pcl/registration/icp.h>
#include <pcl/registration/sample_consensus_prerejective.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/ProcessMemory.h"

namespace {

using Cloud = pcl::PointCloud<pcl::PointNormal>;
using Features = pcl::PointCloud<pcl::FPFHSignature33>;

std::vector<float> readF32(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::vector<float> out(bytes.size() / sizeof(float));
  std::memcpy(out.data(), bytes.data(), out.size() * sizeof(float));
  return out;
}

Cloud::Ptr readCloud(const std::string& prefix, bool normals) {
  const std::vector<float> p = readF32(prefix + "_points.f32");
  const std::vector<float> n = normals ? readF32(prefix + "_normals.f32") : std::vector<float>();
  Cloud::Ptr cloud(new Cloud);
  for (std::size_t i = 0; i + 2 < p.size(); i += 3) {
    pcl::PointNormal q;
    q.x = p[i], q.y = p[i + 1], q.z = p[i + 2];
    if (normals) q.normal_x = n[i], q.normal_y = n[i + 1], q.normal_z = n[i + 2];
    cloud->push_back(q);
  }
  return cloud;
}

Features::Ptr readFeatures(const std::string& prefix) {
  const std::vector<float> f = readF32(prefix + "_fpfh.f32");
  Features::Ptr out(new Features);
  for (std::size_t i = 0; i + 32 < f.size(); i += 33) {
    pcl::FPFHSignature33 s;
    std::copy(f.begin() + long(i), f.begin() + long(i) + 33, s.histogram);
    out->push_back(s);
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: bench_pcl_peer PACK_FOLDER SCAN_FOLDER [ITERATIONS]\n");
    return 1;
  }
  const std::string pack = argv[1], scanFolder = argv[2];
  const int iterations = argc > 3 ? std::atoi(argv[3]) : 5000;
  const nlohmann::json index = nlohmann::json::parse(std::ifstream(pack + "/index.json"));
  const float voxel = index.at("fineVoxelM").get<float>();
  const int workspaces = index.at("workspaces").get<int>();
  const Cloud::Ptr scan = readCloud(scanFolder + "/scan", true);
  const Features::Ptr scanFeatures = readFeatures(scanFolder + "/scan");
  const Cloud::Ptr scanBase = readCloud(scanFolder + "/scan_base", false);
  std::vector<Cloud::Ptr> targets, bases;
  std::vector<Features::Ptr> targetFeatures;
  for (int w = 0; w < workspaces; ++w) {
    const std::string prefix = pack + "/ws" + std::to_string(w);
    targets.push_back(readCloud(prefix, true));
    targetFeatures.push_back(readFeatures(prefix));
    bases.push_back(readCloud(prefix + "_base", true));
  }
  const auto start = std::chrono::steady_clock::now();
  int bestWorkspace = -1;
  double bestFraction = -1;
  Eigen::Matrix4f bestPose = Eigen::Matrix4f::Identity();
  for (int w = 0; w < workspaces; ++w) {
    if (targets[std::size_t(w)]->size() < 3) continue;
    pcl::SampleConsensusPrerejective<pcl::PointNormal, pcl::PointNormal, pcl::FPFHSignature33>
        align;
    align.setInputSource(scan);
    align.setSourceFeatures(scanFeatures);
    align.setInputTarget(targets[std::size_t(w)]);
    align.setTargetFeatures(targetFeatures[std::size_t(w)]);
    align.setMaximumIterations(iterations);
    align.setNumberOfSamples(3);
    align.setCorrespondenceRandomness(5);
    align.setSimilarityThreshold(0.9f);
    align.setMaxCorrespondenceDistance(1.5f * voxel);
    align.setInlierFraction(0.25f);
    Cloud aligned;
    align.align(aligned);
    const double fraction = double(align.getInliers().size()) / double(scan->size());
    if (align.hasConverged() && fraction > bestFraction) {
      bestFraction = fraction;
      bestWorkspace = w;
      bestPose = align.getFinalTransformation();
    }
  }
  Eigen::Matrix4f pose = bestPose;
  if (bestWorkspace >= 0) {
    pcl::IterativeClosestPointWithNormals<pcl::PointNormal, pcl::PointNormal> icp;
    Cloud::Ptr source(new Cloud);
    pcl::transformPointCloud(*scanBase, *source, bestPose);
    icp.setInputSource(source);
    icp.setInputTarget(bases[std::size_t(bestWorkspace)]);
    icp.setMaxCorrespondenceDistance(0.4f * voxel);
    icp.setMaximumIterations(30);
    Cloud refined;
    icp.align(refined);
    pose = icp.getFinalTransformation() * bestPose;
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  nlohmann::json out;
  out["method"] = "pcl";
  out["workspace"] = bestWorkspace;
  out["seconds"] = seconds;
  out["fitness"] = bestFraction;
  out["peak_rss_mb"] = plumb::peakRssMb();
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) out["T"].push_back(pose(r, c));
  std::printf("%s\n", out.dump().c_str());
  return 0;
}
