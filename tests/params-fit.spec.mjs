// Regression: on a phone the parameters panel cut its labels to a letter or two ("U.", "S.",
// "W. v. y. i..." at 320 px: each word of "Whole-vehicle yaw inertia" cut on a line of its own,
// eight lines of them) and at 390 px took four lines for a short one: the value's field, 118 px,
// and its unit kept their place beside the label. Below ~420 px of panel the value now goes
// under its label.
import { test, expect } from '@playwright/test';
import { openPage } from './helpers/sim-page.mjs';

test('on every window width the parameters panel shows each label whole, on lines of a readable width, and its field in the panel', async ({ page }) => {
  test.setTimeout(60_000);
  await openPage(page, '');
  await page.getByTestId('params-open').click();
  await expect(page.getByTestId('params-panel')).toBeVisible();
  for (const width of [320, 360, 390, 430, 480, 800, 1280]) {
    await page.setViewportSize({ width, height: 800 });
    await page.waitForTimeout(100);
    const bad = await page.evaluate(() => {
      const out = [];
      const panel = document.querySelector('[data-testid="params-panel"]').getBoundingClientRect();
      for (const row of document.querySelectorAll('.param')) {
        const head = row.querySelector('.param-head');
        const field = row.querySelector('input, select');
        if (head.scrollWidth > head.clientWidth + 1) out.push(`${row.dataset.name}: its label is cut`);
        const w = row.querySelector('.param-label').getBoundingClientRect().right - head.getBoundingClientRect().left;
        if (w < 150) out.push(`${row.dataset.name}: its label has ${Math.round(w)} px a line`);
        const sym = row.querySelector('.param-sym');
        if (sym.scrollWidth > sym.clientWidth + 1 || sym.getBoundingClientRect().right > head.getBoundingClientRect().left) {
          out.push(`${row.dataset.name}: its symbol runs into its label`);
        }
        const f = field.getBoundingClientRect();
        if (f.left < panel.left || f.right > panel.right) out.push(`${row.dataset.name}: its field leaves the panel`);
      }
      return out;
    });
    expect(bad, `at ${width} px`).toEqual([]);
  }
});
