// SPDX-License-Identifier: MIT
#pragma once
// The one place Relief includes the GL loader: the glad-generated GL 4.5 core header.
#include <glad/gl.h>
