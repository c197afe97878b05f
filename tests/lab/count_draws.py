# SPDX-License-Identifier: MIT
# Prints the number of draw calls in a RenderDoc capture (python3-renderdoc, Debian's /usr/bin/python3).
import sys

import renderdoc as rd

rd.InitialiseReplay(rd.GlobalEnvironment(), [])
cap = rd.OpenCaptureFile()
if cap.OpenFile(sys.argv[1], "", None) != rd.ResultCode.Succeeded:
    sys.exit("cannot open " + sys.argv[1])
status, controller = cap.OpenCapture(rd.ReplayOptions(), None)
if status != rd.ResultCode.Succeeded:
    sys.exit("cannot replay " + sys.argv[1])


def draws(actions):
    return sum((1 if a.flags & rd.ActionFlags.Drawcall else 0) + draws(a.children) for a in actions)


print(draws(controller.GetRootActions()))
controller.Shutdown()
cap.Shutdown()
rd.ShutdownReplay()
