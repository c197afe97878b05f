# SPDX-License-Identifier: MIT
# Prints the draw calls in a RenderDoc capture as "PROGRAM_LABEL COUNT" lines, one per program (python3-renderdoc,
# Debian's /usr/bin/python3). It reads the capture's recorded API calls (its structured data), not a replay:
# replaying a GL capture needs a GLES 3 context on a display, which a headless machine does not have, while
# the calls themselves are what the test asks about (which program each draw used).
import sys
from collections import Counter

import renderdoc as rd

DRAWS = ("glDrawArrays", "glDrawElements", "glDrawArraysInstanced", "glDrawElementsInstanced",
         "glDrawRangeElements", "glDrawElementsBaseVertex", "glMultiDrawArrays", "glMultiDrawElements")


def arg(chunk, name):
    for i in range(chunk.NumChildren()):
        if chunk.GetChild(i).name == name:
            return chunk.GetChild(i)
    return None


rd.InitialiseReplay(rd.GlobalEnvironment(), [])
cap = rd.OpenCaptureFile()
if cap.OpenFile(sys.argv[1], "", None) != rd.ResultCode.Succeeded:
    sys.exit("cannot open " + sys.argv[1])
labels, bound, draws = {}, None, Counter()
for chunk in cap.GetStructuredData().chunks:
    if chunk.name == "glObjectLabel":
        labels[str(arg(chunk, "Resource").AsResourceId())] = arg(chunk, "Label").AsString()
    elif chunk.name == "glUseProgram":
        bound = str(arg(chunk, "program").AsResourceId())
    elif chunk.name in DRAWS:
        draws[labels.get(bound, "unlabelled")] += 1
for label, count in sorted(draws.items()):
    print(label, count)
cap.Shutdown()
rd.ShutdownReplay()
