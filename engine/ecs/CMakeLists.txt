# Entities, dense component storage, views, command buffers, and the system
# schedule. Header-heavy (storages and views are templates); the .cpp files hold
# the non-template halves and the schedule planner.
penumbra_module(ecs
  SOURCES
    command_buffer.cpp
    component.cpp
    registry.cpp
    schedule.cpp
    schedule_plan.cpp
  DEPS penumbra::core
  PRIVATE_DEPS TBB::tbb)
