// Config-file checks shared by the module tests: a config/*.yaml file lists every key of its
// visitable struct.
#pragma once

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <string>

#include "hector/io/config_io.h"
#include "hector/io/yaml_util.h"

namespace hector::test {

/// Every leaf key of `root` (dotted paths of io::ListKeys) is present in the YAML file `path`;
/// for a list of mappings, the list.
template <typename T>
void ExpectEveryKeyPresent(const T& root, const std::string& path) {
  const YAML::Node file = io::ParseYamlFile(path);
  for (const io::KeyInfo& info : io::ListKeys(root)) {
    if (info.type == "mapping") continue;
    YAML::Node node = YAML::Clone(file);
    std::string rest = info.key;
    bool found = true;
    while (found && !rest.empty()) {
      const std::size_t dot = rest.find('.');
      std::string part = rest.substr(0, dot);
      rest = dot == std::string::npos ? "" : rest.substr(dot + 1);
      // a list of mappings (`dropouts[].t`): the list must be there; its elements' keys are
      // documented by `hector config --list` (an empty default list has none to show)
      const bool list = part.size() > 2 && part.compare(part.size() - 2, 2, "[]") == 0;
      if (list) part.resize(part.size() - 2);
      node = node[part];
      found = node.IsDefined() && (!list || node.IsSequence());
      if (list) break;
    }
    EXPECT_TRUE(found) << path << " misses key " << info.key;
  }
}

}  // namespace hector::test
