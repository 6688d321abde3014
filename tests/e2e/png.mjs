// A PNG decoded by the page, for the e2e tests that read pixels: after usePngDecoder(page), code
// the page runs calls `await window.decodePng(base64)` for its ImageData. An img, not fetch():
// the page's CSP allows data: images only.
export const usePngDecoder = (page) =>
  page.evaluate(() => {
    window.decodePng ??= async (b64) => {
      const img = new Image();
      img.src = `data:image/png;base64,${b64}`;
      await img.decode();
      const c = new OffscreenCanvas(img.width, img.height);
      const g = c.getContext('2d');
      g.drawImage(img, 0, 0);
      return g.getImageData(0, 0, img.width, img.height);
    };
  });
