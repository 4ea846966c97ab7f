#pragma once
// The SDK's version. Plugins are compiled against a major version and refused by any other.
namespace furrow::graph {
struct SdkVersion {
  int major;
  int minor;
};
// The version of the furrow_graph library loaded at run time.
SdkVersion sdkVersion();
}  // namespace furrow::graph
