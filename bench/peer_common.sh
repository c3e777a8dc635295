# Sourced by peer_side_by_side.sh and peer_same_flow.sh: LIGGGHTS and Open MPI installed if
# missing, the shared deck copied to a writable build/peer-cache/deck with our inputs beside it,
# its meshes made, dem_peer_engine built; sets `engine` and `law` and leaves the shell in the deck.
if ! command -v liggghts > /dev/null || ! command -v mpirun > /dev/null; then
  sudo=""; [ "$(id -u)" = 0 ] || sudo=sudo
  $sudo apt-get update -qq && $sudo apt-get install -y -qq liggghts openmpi-bin
fi
[ -f "$deck_src/in.contact" ] || { echo "peer deck not found at $deck_src (set DEM_PEER_DECK)" >&2; exit 1; }
mkdir -p "$cache/deck"
cp -rn "$deck_src"/. "$cache/deck/"
cp "$root"/bench/peer/in.* "$cache/deck/"
chmod -R u+w "$cache/deck"
cmake --build "$build" -j2 --target dem_peer_engine > /dev/null
engine=$build/bench/dem_peer_engine
cd "$cache/deck"
mkdir -p restart logs meshes flow
[ -f meshes/plate_hatched.stl ] || python3 tools/make_plate.py meshes > /dev/null
law="-var cmodel hooke -var erest 0.25 -var skin 0.002"
