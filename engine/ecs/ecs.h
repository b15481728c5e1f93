#pragma once
// Everything a game or engine module needs to use the ECS.
#include "ecs/command_buffer.h"
#include "ecs/component.h"
#include "ecs/entity.h"
#include "ecs/registry.h"
#include "ecs/schedule.h"
#include "ecs/system.h"
#include "ecs/view.h"
