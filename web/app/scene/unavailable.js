// The scene where the browser has no WebGL: the same members as createScene's, drawing nothing;
// pictures and video reject with a sentence the page can show.
const noWebGl = () => Promise.reject(new Error('The 3D view needs WebGL2, which this browser does not provide.'));

export function unavailableScene() {
  return {
    available: false,
    canvas: null,
    fit() {},
    setView() {},
    requestRender() {},
    render() {},
    camera: () => null,
    screenPoint: () => null,
    cameraUp: () => null,
    glyphs: [],
    setGlyph: () => false,
    attachMesh: noWebGl,
    stats: () => null,
    scale: null,
    snapshot: noWebGl,
    captureStream: () => null,
    dispose() {},
  };
}
