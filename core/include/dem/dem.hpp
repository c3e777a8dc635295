// Umbrella header of the DEM engine's public API.
#pragma once
#include "dem/config.hpp"
#include "dem/ids.hpp"
#include "dem/status.hpp"
#include "dem/views.hpp"
#include "dem/walls.hpp"
#include "dem/world.hpp"
