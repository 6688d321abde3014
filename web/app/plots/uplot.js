// new uPlot(...) with its canvas drawn by the CPU ({ willReadFrequently: true }, which keeps
// Chrome from rasterising a 2D canvas on the GPU). The plots are redrawn only on a zoom, a resize
// or new data, and on a software GPU (SwiftShader) their paths made the first frames after an open
// take 1.5-2 s and every frame of playback some 40 ms more (docs/design-notes.md).
import uPlot from 'uplot';

export function createUPlot(options, data, target) {
  const proto = HTMLCanvasElement.prototype;
  const getContext = proto.getContext;
  proto.getContext = function (type, attributes) {
    return getContext.call(this, type, type === '2d' ? { ...attributes, willReadFrequently: true } : attributes);
  };
  try {
    return new uPlot(options, data, target); // asks for its context once, here
  } finally {
    proto.getContext = getContext;
  }
}
