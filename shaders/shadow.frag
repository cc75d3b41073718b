// Depth-only pass: the shadow map has no colour attachment; depth is written
// by the fixed function.
#version 330 core

void main() {}
