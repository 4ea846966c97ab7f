#pragma once
// Everything a node author or host needs from the graph SDK.
#include "furrow/graph/errors.h"
#include "furrow/graph/graph.h"
#include "furrow/graph/node.h"
#include "furrow/graph/node_type.h"
#include "furrow/graph/plug.h"
#include "furrow/graph/plugin.h"
#include "furrow/graph/registry.h"
#include "furrow/graph/serialization.h"
#include "furrow/graph/value.h"
#include "furrow/graph/version.h"
