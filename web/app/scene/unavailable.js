// The scene where the browser has no WebGL: every member of createScene's (scene/index.js),
// drawing nothing: lookups answer null (or false for "no such item"), pictures reject and video
// frames throw with a sentence the page can show.
const NO_WEBGL = 'The 3D view needs WebGL2, which this browser does not provide.';
const noWebGl = () => Promise.reject(new Error(NO_WEBGL));

export function unavailableScene() {
  return {
    available: false,
    canvas: null,
    fit() {},
    setView() {},
    setProgression() {},
    requestRender() {},
    render() {},
    camera: () => null,
    cameraUp: () => null,
    screenPoint: () => null,
    scale: null,
    glyphs: [],
    setGlyph: () => false,
    attachMesh: noWebGl,
    setReferenceFrame: () => false,
    projectPoint: () => null,
    referenceFrame: null,
    trailPath: () => null,
    stats: () => null,
    snapshot: noWebGl,
    captureStream: () => null,
    videoFrames() {
      throw new Error(NO_WEBGL);
    },
    dispose() {},
  };
}
