# The frame graph's Vulkan backend: fg stays free of Vulkan, gpu free of fg.
penumbra_module(fg_vulkan SOURCES vulkan_mapping.cpp vulkan_backend.cpp frame_resources.cpp DEPS penumbra::fg penumbra::gpu)
