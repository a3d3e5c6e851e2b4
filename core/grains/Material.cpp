#include "grains/Material.hpp"
