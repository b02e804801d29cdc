// The address keeps the top view's camera, as it keeps every other setting of the view: a course
// page's link with camera=fit opens on the whole path, not on the car. Follow (the default) is
// left out; a panned or zoomed view is the user's own and is not written.
import { test, expect } from '@playwright/test';
import { watchPage } from './helpers/page-watch.mjs';
import { openPage } from './helpers/sim-page.mjs';

const search = (page) => new URL(page.url()).search;

test('camera=fit opens fitting the path, the camera buttons write the address, a bad value is named', async ({ page, baseURL }) => {
  const watch = await watchPage(page, baseURL);
  await openPage(page, '?steer=3&camera=fit');
  const view = page.getByTestId('top-view');
  await expect(page.getByTestId('camera-fit'), 'camera=fit').toHaveAttribute('aria-pressed', 'true');
  await expect(page.getByTestId('camera-follow')).toHaveAttribute('aria-pressed', 'false');
  await expect(view).toHaveAttribute('data-camera', 'fit');
  await expect(page.getByTestId('url-messages')).toBeHidden();

  await page.getByTestId('camera-follow').click();
  await expect(view).toHaveAttribute('data-camera', 'follow');
  await expect.poll(() => search(page), { message: 'follow: the default, left out' }).toBe('?steer=3');
  await page.getByTestId('camera-fit').click();
  await expect.poll(() => search(page), { message: 'Fit path written' }).toBe('?steer=3&camera=fit');

  // The address opens as it was left.
  await page.reload();
  await expect(page.getByTestId('play')).toBeEnabled({ timeout: 30_000 });
  await expect(view).toHaveAttribute('data-camera', 'fit');

  // Dragged, the view is the user's own ("free"): not a setting, so the address drops the mode.
  const box = await view.boundingBox();
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  await page.mouse.down();
  await page.mouse.move(box.x + box.width / 2 + 60, box.y + box.height / 2 + 30, { steps: 5 });
  await page.mouse.up();
  await expect(view).toHaveAttribute('data-camera', 'free');
  await expect.poll(() => search(page), { message: 'a panned view is not written' }).toBe('?steer=3');
  watch.expectClean();

  await openPage(page, '?camera=zoom');
  await expect(page.getByTestId('url-messages')).toContainText('camera=zoom is not one of follow, fit; using follow');
  await expect(view).toHaveAttribute('data-camera', 'follow');
});
