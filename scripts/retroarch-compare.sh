#!/usr/bin/env bash
# Compares cgvk-preset's picture of a Cg preset (.cgp) with RetroArch's
# screenshot of a GLSL preset (.glslp) for the same input image, size and
# frame count: RetroArch (Debian 12's 1.14, GL driver) runs headless under
# Xvfb on Mesa's llvmpipe with the test core of tests/retroarch/core, which
# shows the input image unchanged every frame. tests/retroarch/README.md
# says how frames are counted and what the screenshot covers.
#
# Usage:
#   scripts/retroarch-compare.sh [options] CGP GLSLP [CGP GLSLP ...]
#   scripts/retroarch-compare.sh [options] --list FILE   (lines "CGP GLSLP"; # comments;
#                                                         relative paths from FILE's folder)
# Options:
#   --input PNG         the input image (default tests/retroarch/presets/scene.png)
#   --size WxH          the viewport, i.e. both pictures' size (default 4 times the input)
#   --frames N          frames drawn, N >= 3 (default 3): the pictures are of frame N,
#                       whose frame count is N - 1
#   --tolerance N       a pixel differs when a channel is more than N of 255 off (default 8)
#   --max-fraction F    a pair matches when at most F of its pixels differ (default 0.01)
#   --keep DIR          keep each pair's pictures, config and logs in DIR/NAME/
#   --timeout S         seconds each program may run (default 120)
#   --exact-textures    cgvk-preset without --gl-textures: by default it draws the Cg preset
#                       with RetroArch's GL textures (power-of-two sizes), as RetroArch's Cg
#                       driver showed it, which is what the GLSL preset is held to
#   -v, --verbose       say what runs, and each pair's time
# Environment: BUILD_DIR (default build/ of this checkout) holds bin/cgvk-preset,
# bin/cgvk-png-compare and lib/cgvk_testimage_libretro.so; CGVK_PRESET,
# CGVK_PNG_COMPARE, CGVK_TESTIMAGE_CORE and RETROARCH name them one by one.
# Prints one line a pair and a summary; exit status 0 when every pair
# matches, 1 when one does not or a run fails, 2 on a bad command line.
set -uo pipefail

root=$(cd "$(dirname "$0")/.." && pwd)
build_dir=${BUILD_DIR:-$root/build}
cgvk_preset=${CGVK_PRESET:-$build_dir/bin/cgvk-preset}
png_compare=${CGVK_PNG_COMPARE:-$build_dir/bin/cgvk-png-compare}
core=${CGVK_TESTIMAGE_CORE:-$build_dir/lib/cgvk_testimage_libretro.so}
retroarch=${RETROARCH:-retroarch}

input=$root/tests/retroarch/presets/scene.png
size=""
frames=3
tolerance=8
max_fraction=0.01
keep=""
timeout_s=120
verbose=0
pairs=()

usage() {
  echo "retroarch-compare: $1" >&2
  echo "usage: $0 [--input PNG] [--size WxH] [--frames N] [--tolerance N] [--max-fraction F]" \
       "[--keep DIR] [--timeout S] [-v] (CGP GLSLP ... | --list FILE)" >&2
  exit 2
}

# absolute PATH: PATH from the current folder (RetroArch reads a relative
# preset path from its shader folder).
absolute() {
  case "$1" in /*) echo "$1" ;; *) echo "$PWD/$1" ;; esac
}

# read_list FILE: appends its pairs to `pairs`, relative paths taken from FILE's folder.
read_list() {
  local file=$1 dir cgp glslp extra
  [ -r "$file" ] || usage "cannot read list $file"
  dir=$(cd "$(dirname "$file")" && pwd)
  while read -r cgp glslp extra || [ -n "${cgp:-}" ]; do
    case "${cgp:-}" in ''|'#'*) continue ;; esac
    if [ -z "${glslp:-}" ] || [ -n "${extra:-}" ]; then
      usage "$file: '$cgp ${glslp:-} ${extra:-}' is not 'CGP GLSLP'"
    fi
    case "$cgp" in /*) ;; *) cgp=$dir/$cgp ;; esac
    case "$glslp" in /*) ;; *) glslp=$dir/$glslp ;; esac
    pairs+=("$cgp" "$glslp")
  done < "$file"
}

gl_textures=(--gl-textures)
while [ $# -gt 0 ]; do
  case "$1" in
    --input) [ $# -ge 2 ] || usage "--input needs a value"; input=$2; shift 2 ;;
    --size) [ $# -ge 2 ] || usage "--size needs a value"; size=$2; shift 2 ;;
    --frames) [ $# -ge 2 ] || usage "--frames needs a value"; frames=$2; shift 2 ;;
    --tolerance) [ $# -ge 2 ] || usage "--tolerance needs a value"; tolerance=$2; shift 2 ;;
    --max-fraction) [ $# -ge 2 ] || usage "--max-fraction needs a value"; max_fraction=$2; shift 2 ;;
    --keep) [ $# -ge 2 ] || usage "--keep needs a value"; keep=$2; shift 2 ;;
    --timeout) [ $# -ge 2 ] || usage "--timeout needs a value"; timeout_s=$2; shift 2 ;;
    --list) [ $# -ge 2 ] || usage "--list needs a value"; read_list "$2"; shift 2 ;;
    --exact-textures) gl_textures=(); shift ;;
    -v|--verbose) verbose=1; shift ;;
    -h|--help) sed -n '2,/^set -uo/p' "$0" | sed '$d; s/^# \{0,1\}//'; exit 0 ;;
    -*) usage "unknown option $1" ;;
    *) [ $# -ge 2 ] || usage "'$1' has no GLSLP to go with it"; pairs+=("$(absolute "$1")" "$(absolute "$2")"); shift 2 ;;
  esac
done

[ ${#pairs[@]} -gt 0 ] || usage "no pairs given"
if ! [[ "$frames" =~ ^[0-9]+$ ]] || [ "$frames" -lt 3 ]; then
  usage "--frames: '$frames' is not a whole number of at least 3"
fi
[[ "$tolerance" =~ ^[0-9]+$ ]] || usage "--tolerance: '$tolerance' is not a whole number"
[[ "$timeout_s" =~ ^[0-9]+$ ]] || usage "--timeout: '$timeout_s' is not a whole number of seconds"
[ -z "$size" ] || [[ "$size" =~ ^[1-9][0-9]*x[1-9][0-9]*$ ]] || usage "--size: '$size' is not WxH"
[ -r "$input" ] || usage "cannot read the input image $input"
input=$(absolute "$input")
core=$(absolute "$core")
for tool in "$cgvk_preset" "$png_compare"; do
  [ -x "$tool" ] || usage "$tool is missing: build it (BUILD_DIR=$build_dir)"
done
[ -r "$core" ] || usage "$core is missing: build it (BUILD_DIR=$build_dir)"
command -v "$retroarch" > /dev/null || usage "$retroarch not found (apt-get install retroarch)"
command -v xvfb-run > /dev/null || usage "xvfb-run not found (apt-get install xvfb)"

# png_size FILE: "WxH" from the PNG header, "" when it is not a PNG.
png_size() {
  local bytes
  read -r -a bytes <<< "$(od -An -tu1 -w24 -N24 "$1" 2>/dev/null)"
  [ ${#bytes[@]} -eq 24 ] && [ "${bytes[1]}" = 80 ] && [ "${bytes[2]}" = 78 ] && [ "${bytes[3]}" = 71 ] || return 0
  echo "$(( (bytes[16] << 24) | (bytes[17] << 16) | (bytes[18] << 8) | bytes[19] ))x$(( (bytes[20] << 24) | (bytes[21] << 16) | (bytes[22] << 8) | bytes[23] ))"
}

input_size=$(png_size "$input")
[ -n "$input_size" ] || usage "$input is not a PNG file"
if [ -z "$size" ]; then
  size="$(( ${input_size%x*} * 4 ))x$(( ${input_size#*x} * 4 ))"
fi
[[ "$size" =~ ^[1-9][0-9]*x[1-9][0-9]*$ ]] || usage "--size: '$size' is not WxH"
width=${size%x*}
height=${size#*x}

work=$(mktemp -d "${TMPDIR:-/tmp}/retroarch-compare.XXXXXX") || exit 1
trap 'rm -rf "$work"' EXIT

# write_config DIR: RetroArch's whole configuration for one run, every
# folder inside DIR (README.md says why each key is there).
write_config() {
  local dir=$1 sub
  for sub in home saves states system screenshots cache playlists shaders cores logs thumbnails; do
    mkdir -p "$dir/$sub"
  done
  cat > "$dir/retroarch.cfg" <<EOF
config_save_on_exit = "false"
video_driver = "gl"
video_context_driver = "x"
video_fullscreen = "false"
video_windowed_fullscreen = "false"
video_window_custom_size_enable = "true"
video_windowed_position_width = "$width"
video_windowed_position_height = "$height"
video_windowed_position_x = "0"
video_windowed_position_y = "0"
video_window_save_positions = "false"
video_window_show_decorations = "false"
aspect_ratio_index = "23"
custom_viewport_width = "$width"
custom_viewport_height = "$height"
custom_viewport_x = "0"
custom_viewport_y = "0"
video_scale_integer = "false"
video_crop_overscan = "false"
video_rotation = "0"
video_allow_rotate = "false"
video_smooth = "true"
video_vsync = "false"
video_threaded = "false"
video_black_frame_insertion = "0"
video_shader_enable = "true"
video_gpu_screenshot = "true"
video_font_enable = "false"
video_msg_bgcolor_enable = "false"
menu_driver = "rgui"
menu_enable_widgets = "false"
rgui_show_start_screen = "false"
fps_show = "false"
framecount_show = "false"
statistics_show = "false"
memory_show = "false"
notification_show_screenshot = "false"
notification_show_autoconfig = "false"
notification_show_config_override_load = "false"
notification_show_remap_load = "false"
notification_show_refresh_rate = "false"
notification_show_set_initial_disk = "false"
input_overlay_enable = "false"
audio_driver = "null"
audio_enable = "false"
input_driver = "null"
input_joypad_driver = "null"
midi_driver = "null"
camera_driver = "null"
location_driver = "null"
record_driver = "null"
pause_nonactive = "false"
gamemode_enable = "false"
suspend_screensaver_enable = "false"
builtin_imageviewer_enable = "false"
history_list_enable = "false"
content_runtime_log = "false"
auto_shaders_enable = "false"
auto_overrides_enable = "false"
auto_remaps_enable = "false"
rewind_enable = "false"
run_ahead_enabled = "false"
savestate_auto_load = "false"
savestate_auto_save = "false"
network_cmd_enable = "false"
savefile_directory = "$dir/saves"
savestate_directory = "$dir/states"
system_directory = "$dir/system"
screenshot_directory = "$dir/screenshots"
cache_directory = "$dir/cache"
playlist_directory = "$dir/playlists"
content_favorites_path = "$dir/playlists/favorites.lpl"
video_shader_dir = "$dir/shaders"
libretro_directory = "$dir/cores"
libretro_info_path = "$dir/cores"
thumbnails_directory = "$dir/thumbnails"
log_dir = "$dir/logs"
EOF
}

# retroarch_reason LOG: why a run failed, from RetroArch's log.
retroarch_reason() {
  local line
  line=$(grep -m1 -E 'Shader log:.*error|\[ERROR\] Failed to (compile|link)|Could not read root preset|Failed to parse GLSL' "$1")
  [ -n "$line" ] || line=$(grep -m1 -E '\[ERROR\]' "$1" | grep -v -E 'Wayland|audio')
  [ -n "$line" ] || line=$(tail -n1 "$1")
  echo "$line" | sed -E 's/^\[(ERROR|WARN|INFO)\] //; s/^Shader log: //' | cut -c1-160
}

# run_retroarch GLSLP DIR: RetroArch's screenshot of frame `frames` in DIR/ra.png;
# prints why when it fails.
run_retroarch() {
  local glslp=$1 dir=$2 rc
  write_config "$dir"
  # --max-frames=M runs the core M times and then draws that frame twice
  # more before the screenshot (README.md): M + 2 frames in all.
  local command=(env HOME="$dir/home" XDG_CONFIG_HOME="$dir/home/.config" XDG_CACHE_HOME="$dir/home/.cache"
    XDG_DATA_HOME="$dir/home/.local/share" XDG_RUNTIME_DIR="$dir/home" DBUS_FATAL_WARNINGS=0
    timeout "$timeout_s" xvfb-run -a -s "-screen 0 ${width}x${height}x24"
    "$retroarch" --verbose --config "$dir/retroarch.cfg" -L "$core" "$input" --set-shader "$glslp"
    --max-frames=$((frames - 2)) --max-frames-ss --max-frames-ss-path="$dir/ra.png")
  [ $verbose = 0 ] || echo "  ${command[*]}" >&2
  chmod 700 "$dir/home"
  "${command[@]}" > "$dir/retroarch.log" 2>&1
  rc=$?
  if [ $rc -eq 124 ]; then echo "timed out after ${timeout_s} s"; return 1; fi
  if [ $rc -ne 0 ]; then echo "exit $rc: $(retroarch_reason "$dir/retroarch.log")"; return 1; fi
  if grep -q -E 'falling back to stock' "$dir/retroarch.log"; then
    echo "shader: $(retroarch_reason "$dir/retroarch.log")"
    return 1
  fi
  [ -f "$dir/ra.png" ] || { echo "no screenshot: $(retroarch_reason "$dir/retroarch.log")"; return 1; }
  local shot
  shot=$(png_size "$dir/ra.png")
  [ "$shot" = "$size" ] || { echo "screenshot is ${shot:-not a PNG}, not $size"; return 1; }
}

# run_cgvk CGP DIR: cgvk-preset's picture of frame `frames` in DIR/cgvk.png;
# prints why when it fails.
run_cgvk() {
  local cgp=$1 dir=$2 rc
  local command=("$cgvk_preset" "$cgp" "$input" "$dir/cgvk.png" --size "$size" --frames "$frames" --frame-count 0
                 "${gl_textures[@]}")
  [ $verbose = 0 ] || echo "  ${command[*]}" >&2
  timeout "$timeout_s" "${command[@]}" > "$dir/cgvk-preset.log" 2>&1
  rc=$?
  if [ $rc -eq 124 ]; then echo "timed out after ${timeout_s} s"; return 1; fi
  if [ $rc -ne 0 ]; then
    echo "exit $rc: $(grep -m1 -E 'error' "$dir/cgvk-preset.log" || head -n1 "$dir/cgvk-preset.log")" | cut -c1-200
    return 1
  fi
  local picture
  picture=$(png_size "$dir/cgvk.png")
  [ "$picture" = "$size" ] || { echo "picture is ${picture:-not a PNG}, not $size"; return 1; }
}

# seconds_since START: the seconds from START (date +%s.%N) to now, "1.23".
seconds_since() {
  awk -v start="$1" -v now="$(date +%s.%N)" 'BEGIN { printf "%.2f", now - start }'
}

matched=0
differed=0
failed=0
started=$(date +%s.%N)
for ((i = 0; i < ${#pairs[@]}; i += 2)); do
  cgp=${pairs[i]}
  glslp=${pairs[i + 1]}
  name=$(basename "$cgp" .cgp)
  dir=$work/$((i / 2))-$name
  mkdir -p "$dir"
  pair_started=$(date +%s.%N)
  [ $verbose = 0 ] || echo "$name: $cgp vs $glslp, $size, $frames frames" >&2
  if [ ! -r "$cgp" ]; then
    line="cgvk-preset failed (cannot read $cgp)"
  elif [ ! -r "$glslp" ]; then
    line="retroarch failed (cannot read $glslp)"
  elif ! reason=$(run_cgvk "$cgp" "$dir"); then
    line="cgvk-preset failed ($reason)"
  elif ! reason=$(run_retroarch "$glslp" "$dir"); then
    line="retroarch failed ($reason)"
  else
    result=$("$png_compare" "$dir/cgvk.png" "$dir/ra.png" --tolerance "$tolerance" \
      --max-fraction "$max_fraction" --diff "$dir/diff.png" 2>&1)
    rc=$?
    numbers=$(echo "$result" | sed -n -E 's/.*, (max [0-9]+), (mean [0-9.]+), ([0-9.]+% over [0-9]+) .*/\1, \2, \3/p')
    case $rc in
      0) line="match ($numbers)" ;;
      1) line="differs (${numbers:-$result})" ;;
      *) line="compare failed ($result)" ;;
    esac
  fi
  case "$line" in
    match*) matched=$((matched + 1)) ;;
    differs*) differed=$((differed + 1)) ;;
    *) failed=$((failed + 1)) ;;
  esac
  if [ $verbose = 1 ]; then
    line="$line [$(seconds_since "$pair_started") s]"
  fi
  echo "$name: $line"
  if [ -n "$keep" ]; then
    mkdir -p "$keep/$name"
    cp "$dir"/*.png "$dir"/*.log "$dir"/retroarch.cfg "$keep/$name/" 2> /dev/null
  fi
done
total=$((matched + differed + failed))
elapsed=$(seconds_since "$started")
echo "$total pairs: $matched match, $differed differ, $failed failed (${elapsed} s, $size, $frames frames)"
[ $matched -eq $total ]
