# Every GLSL source, compiled to build/shaders/<file name>.spv.
penumbra_shaders(penumbra_shaders SOURCES
  anim/skin.comp
  render/depth.vert
  render/shade.vert
  render/shade_shadowed.frag
  render/shade_unshadowed.frag
  render/shade_visibility.frag
  shadow/shadow_view.vert
  shadow/shadow_layered.vert
  shadow/shadow_layered.geom
  shadow/shadow_multiview.vert
  shadow/resolve_mvr.comp
  shadow/resolve_pcss.comp
  shadow/resolve_vir.comp
  points/vir_generate.comp
  points/vir_tiles.comp
  points/vir_cull.comp
  points/vir_args.comp
  points/vir_splat.comp
  test/fill.comp
  test/triangle.vert
  test/color.frag
)
