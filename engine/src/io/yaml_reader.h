// docksim — reading YAML with exact error locations (the class is in the public
// docksim/yaml_node.h, for other docksim libraries' files).
#pragma once

#include "docksim/yaml_node.h"
