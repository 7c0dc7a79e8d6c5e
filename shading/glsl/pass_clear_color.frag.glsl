// Transparent black: where a stencil test lets it through (the background of a relit frame,
// before its ink is drawn again).
layout(location = 0) out vec4 oColor;

void main() { oColor = vec4(0.0f); }
