# Sourced by scripts that need an X server: `source scripts/xvfb.sh; start_private_xvfb 91 120`.
# Without DISPLAY it starts Xvfb on the first free display in [FIRST, LAST], exports DISPLAY, sets XVFB_PID and
# kills it on exit. With DISPLAY set it does nothing.
start_private_xvfb() {
  XVFB_PID=""
  if [[ -n "${DISPLAY:-}" ]] || ! command -v Xvfb >/dev/null; then return 0; fi
  local n
  for n in $(seq "$1" "$2"); do
    if [[ ! -e /tmp/.X11-unix/X$n && ! -e /tmp/.X$n-lock ]]; then
      Xvfb ":$n" -screen 0 1280x720x24 -nolisten tcp >/dev/null 2>&1 &
      XVFB_PID=$!
      export DISPLAY=":$n"
      for _ in $(seq 50); do [[ -e /tmp/.X11-unix/X$n ]] && break; sleep 0.1; done
      break
    fi
  done
  trap '[[ -n "$XVFB_PID" ]] && kill "$XVFB_PID" 2>/dev/null || true' EXIT
}
