# The buildings the cross-building tools run on, each with its model and pack: sourced by them.
#   building_packs OUT ROOT
# sets $plumb (the release or ci build's) and the associative array models[name]=model file,
# synthesises the apartment and the lab into OUT and prepares OUT/<name>.plumbpack of each
# building that has none. Needs ../shared/data beside the clone.
building_packs() {
  local out=$1 root=$2
  declare -gA models
  local data="$root/../shared/data"
  plumb=""
  for b in release ci; do
    if [ -x "$root/build/$b/bin/plumb" ]; then plumb="$root/build/$b/bin/plumb"; break; fi
  done
  [ -n "$plumb" ] || { echo "no plumb built (cmake --build --preset release)" >&2; return 1; }
  [ -d "$data/ifc" ] || { echo "no shared data at $data" >&2; return 1; }
  mkdir -p "$out"
  models=(
    [AC20]="$data/ifc/AC20-FZK-Haus.ifc" [AC11]="$data/ifc/AC11-FZK-Haus-IFC.ifc"
    [AC90R1]="$data/ifc/AC90R1-niedriha-V2-2x3.ifc" [IfcOpenHouse]="$data/ifc/IfcOpenHouse_IFC4.ifc"
    [duplex]="$data/ifc/duplex.ifc" [example]="$data/ifc/example.ifc"
    [sample]="$data/ifc/tested_sample_project.ifc" [house]="$data/dae/small_house.world"
  )
  local kind name
  for kind in apartment lab; do
    name=$([ $kind = apartment ] && echo apt || echo lab)
    [ -f "$out/$name/model.glb" ] || "$plumb" synth $kind -o "$out/$name" > /dev/null
    models[$name]="$out/$name/model.glb"
  done
  for name in "${!models[@]}"; do
    [ -f "$out/$name.plumbpack" ] || "$plumb" prepare "${models[$name]}" -o "$out/$name.plumbpack" -q > /dev/null
  done
}
