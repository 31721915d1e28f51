#pragma once
// How the renderer smooths edges (renderer.h, RendererAssets::antialias).
namespace chutesim::render {

// kEdge: a pass over the finished frame that blends the pixels on edges (edge_antialias.h; the
// default: at 1280x720 it costs 4 ms a frame against 4x multisampling's 11 ms under llvmpipe);
// kMultisample: RendererAssets::msaa_samples per pixel, resolved at the frame's end, the more
// faithful on thin lines; kNone: hard edges, the fastest.
enum class Antialias { kEdge, kMultisample, kNone };

}  // namespace chutesim::render
