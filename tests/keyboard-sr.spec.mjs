// What a keyboard-only or screen-reader user meets, from an audit of both pages. Regressions:
// the top view's focus ring was clipped away; parameter fields were read without unit or range;
// compare mode's four Kl boxes were all named "Kl"; focus fell to the page's body when the button
// that had it went away; the Export menu stayed open over where Tab went; a pressed toggle looked
// focused; the experiments page read each step of a run's progress out, twice over; its quick
// speeds were read as "10", "20", "30"; its bad "Add a Kl" value was not marked invalid.
import { test, expect } from '@playwright/test';
import { openPage } from './helpers/sim-page.mjs';

test.use({ viewport: { width: 1280, height: 800 } });

/** Presses Tab until `testid` has the focus (at most `max` presses). */
async function tabTo(page, testid, max = 60) {
  for (let i = 0; i < max; i++) {
    if (await page.evaluate((id) => document.activeElement?.dataset?.testid === id, testid)) return;
    await page.keyboard.press('Tab');
  }
  throw new Error('Tab never reached ' + testid);
}

test('the live page: focus ring, names and descriptions, and where focus goes', async ({ page }) => {
  await openPage(page, '?compare=1&kl=abc');
  // The top view's ring is drawn inside it (its box clips outside).
  await page.getByTestId('url-messages-close').focus();
  await page.keyboard.press('Enter'); // Dismiss: its button goes, focus moves on to Play
  await expect(page.getByTestId('url-messages')).toBeHidden();
  await expect(page.getByTestId('play')).toBeFocused();
  await tabTo(page, 'top-view');
  const ring = await page.getByTestId('top-view').evaluate((c) => {
    const s = getComputedStyle(c);
    return { visible: c.matches(':focus-visible'), style: s.outlineStyle, offset: parseFloat(s.outlineOffset), width: parseFloat(s.outlineWidth) };
  });
  expect(ring.visible && ring.style === 'solid').toBe(true);
  expect(ring.offset + ring.width, 'the ring lies inside the canvas').toBeLessThanOrEqual(0);

  // A pressed toggle's border is not the focus ring's colour.
  const pressed = await page.getByTestId('compare').evaluate((b) => getComputedStyle(b).borderTopColor);
  await page.getByTestId('play').focus();
  await page.keyboard.press('Shift+Tab');
  await page.keyboard.press('Tab');
  const focusRing = await page.getByTestId('play').evaluate((b) => getComputedStyle(b).outlineColor);
  expect(pressed).not.toBe(focusRing);

  // Each compare box names its car.
  for (let v = 0; v < 3; v++) await expect(page.getByTestId('kl-' + v)).toHaveAccessibleName('Kl of car ' + (v + 1));
  // The 4th car's button gives the focus to the new car's box; its × to the button again.
  await page.getByTestId('vehicle-add').focus();
  await page.keyboard.press('Enter');
  await expect(page.getByTestId('kl-3')).toBeFocused();
  await page.getByTestId('vehicle-remove').focus();
  await page.keyboard.press('Enter');
  await expect(page.getByTestId('vehicle-add')).toBeFocused();

  // Tab out of the open Export menu closes it.
  await page.getByTestId('export-menu').focus();
  await page.keyboard.press('Enter');
  const menu = page.locator('#export-menu');
  await expect(menu).toHaveJSProperty('open', true);
  const last = menu.locator('button').last();
  await last.focus();
  await page.keyboard.press('Tab');
  await expect(menu).toHaveJSProperty('open', false);

  // A parameter field is described by its unit and allowed range.
  await page.getByTestId('params-open').click();
  await expect(page.getByTestId('param-mass_sprung_kg')).toHaveAccessibleDescription(/range 50 .* 20000 kg/);
});

test('the experiments page: one announcement per result, named speeds, a bad Kl marked', async ({ page }) => {
  await page.goto('./experiments.html');
  const speed = page.getByTestId('exp-speed');
  await expect(speed).toBeEnabled({ timeout: 30_000 });
  await expect(page.getByTestId('exp-announce')).toHaveText(/^Figures ready: /);
  // Only one live region speaks of the run, and not of its progress.
  expect(await page.evaluate(() => document.querySelector('[data-testid="exp-status"]').closest('[aria-live], [role="status"]'))).toBeNull();
  const announced = await page.evaluate(async () => {
    const el = document.querySelector('[data-testid="exp-announce"]');
    const seen = [];
    const mo = new MutationObserver(() => seen.push(el.textContent));
    mo.observe(el, { subtree: true, childList: true, characterData: true });
    document.querySelector('[data-speed="30"]').click();
    await new Promise((r) => setTimeout(r, 3000));
    mo.disconnect();
    return seen;
  });
  expect(announced.length, JSON.stringify(announced)).toBe(1);
  expect(announced[0]).toMatch(/^Figures ready: /);
  for (const v of ['10', '20', '30']) await expect(page.locator(`[data-speed="${v}"]`)).toHaveAccessibleName(v + ' m/s');
  const custom = page.getByTestId('exp-kl-custom');
  await custom.fill('7');
  await page.getByTestId('exp-kl-add').click();
  await expect(custom).toHaveAttribute('aria-invalid', 'true');
  await custom.fill('0.5');
  await page.getByTestId('exp-kl-add').click();
  await expect(custom).toHaveAttribute('aria-invalid', 'false');
});
