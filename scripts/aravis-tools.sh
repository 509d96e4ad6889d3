# Sourced: aravis' own arv-camera-test and arv-fake-gv-camera, built from an
# aravis source tree of the installed version (0.8.26 on Debian 12), since
# Debian's aravis-tools-cli ships neither. Their two private headers
# (arvdebugprivate.h, arvgvstreamprivate.h) are reduced to the three
# constants and two exported functions they use.
#   build_aravis_tools ARAVIS_SRC WORK_DIR
# leaves WORK_DIR/arvcameratest and WORK_DIR/arvfakegvcamera.
build_aravis_tools() {
  local src="$1" work="$2" tool
  cat > "$work/private_shim.h" <<'EOF'
/* What arvcameratest.c and arvfakegvcamera.c take from aravis' private
 * arvdebugprivate.h and arvgvstreamprivate.h (values as of 0.8.26). */
#include <arv.h>
#define ARV_GV_STREAM_INITIAL_PACKET_TIMEOUT_US_DEFAULT 1000
#define ARV_GV_STREAM_PACKET_TIMEOUT_US_DEFAULT 20000
#define ARV_GV_STREAM_FRAME_RETENTION_US_DEFAULT 100000
gboolean arv_debug_enable (const char *category_selection);
void arv_debug_print_infos (void);
EOF
  for tool in arvcameratest arvfakegvcamera; do
    sed -e 's|#include <arvdebugprivate.h>|#include "private_shim.h"|' -e '/#include <arvgvstreamprivate.h>/d' \
      "$src/$tool.c" > "$work/$tool.c"
    # shellcheck disable=SC2046
    gcc -O2 -o "$work/$tool" "$work/$tool.c" $(pkg-config --cflags --libs aravis-0.8)
  done
}

# The lines of a script run in a private network namespace (unshare -rn)
# that start N fake cameras on 127.0.0.2, .3, ... (one GVCP port each),
# serial numbers PREFIX0.., their PIDs in the array `fakes`.
#   fake_cameras_script WORK_DIR N PREFIX
fake_cameras_script() {
  cat <<EOF
ip link set lo up
fakes=()
for i in \$(seq 0 $(($2 - 1))); do
  ip addr add 127.0.0.\$((i + 2))/32 dev lo
  "$1/arvfakegvcamera" -i 127.0.0.\$((i + 2)) -s $3\$i > "$1/fake\$i.log" 2>&1 &
  fakes+=(\$!)
done
sleep 1.5
EOF
}
