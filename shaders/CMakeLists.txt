# Every GLSL source, compiled to build/shaders/<file name>.spv.
penumbra_shaders(penumbra_shaders SOURCES
  anim/skin.comp
  render/depth.vert
  render/shade.vert
  render/shade_shadowed.frag
  render/shade_unshadowed.frag
  test/fill.comp
  test/triangle.vert
  test/color.frag
)
