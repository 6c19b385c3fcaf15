// Everything needed to load, override, dump and document visitable config structs:
//   io::LoadYamlFile(path, &root);                 // file -> struct (partial, validated)
//   io::ApplyOverrides(set_values, &root);         // "--set key=value" list
//   std::string yaml = io::WriteYaml(root);        // effective config for the log
//   std::string help = io::FormatKeyTable(io::ListKeys(root));
#pragma once

#include "hector/io/key_list.h"
#include "hector/io/override.h"
#include "hector/io/yaml_reader.h"
#include "hector/io/yaml_writer.h"
