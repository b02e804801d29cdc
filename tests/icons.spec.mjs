// Regression: the pages' only icon was an SVG, which not every browser shows (Safari long did not),
// and iOS's home screen takes an apple-touch-icon, without which a link saved there shows a
// screenshot of the page. Each page now links a 32 px PNG and a 180 px apple-touch-icon beside it,
// drawn from web/favicon.svg; each is served with its type and has the size it declares.
import { test, expect } from '@playwright/test';

/** Width and height of a PNG, from its IHDR chunk. */
function pngSize(buf) {
  expect(buf.subarray(0, 8).equals(Buffer.from([0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a]))).toBe(true);
  return [buf.readUInt32BE(16), buf.readUInt32BE(20)];
}

for (const path of ['./', './experiments.html']) {
  test(`${path}: every icon it links is served, with its type and its size`, async ({ page }) => {
    await page.goto(path);
    const links = await page.locator('link[rel~="icon"], link[rel="apple-touch-icon"]').evaluateAll((els) =>
      els.map((l) => ({ rel: l.rel, href: l.href, type: l.type, sizes: l.getAttribute('sizes') })));
    expect(links.map((l) => l.rel).sort()).toEqual(['apple-touch-icon', 'icon', 'icon']);
    for (const l of links) {
      const res = await page.request.get(l.href);
      expect(res.status(), l.href).toBe(200);
      const type = res.headers()['content-type'].split(';')[0];
      if (l.type) expect(type, l.href).toBe(l.type);
      if (l.href.endsWith('.png')) {
        expect(type).toBe('image/png');
        const [w, h] = pngSize(await res.body());
        const want = l.rel === 'apple-touch-icon' ? 180 : Number(l.sizes.split('x')[0]);
        expect([w, h], l.href).toEqual([want, want]);
      }
    }
  });
}
