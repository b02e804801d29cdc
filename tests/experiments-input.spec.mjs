// The experiments page's handling of bad input, as the live simulator's: the amplitude field
// says what it corrected, with the range, and shows the value in force; the address names a key
// given twice, a key it does not know, a rounded amplitude or ratio, and a number written in hex.
import { test, expect } from '@playwright/test';
import { watchPage } from './helpers/page-watch.mjs';

/** Waits until the page is ready with the settings it has now, failing early on a page problem. */
async function waitReady(page, watch) {
  await expect(page.getByTestId('exp-status')).toHaveText('ready', { timeout: 30_000 });
  watch.expectClean('the experiments page');
}

/** Opens the page at `query`, ready, and returns its watch and its notice box, which must show. */
async function openWithNotices(page, baseURL, query) {
  const watch = await watchPage(page, baseURL);
  await page.goto('./experiments.html' + query);
  await waitReady(page, watch);
  const box = page.getByTestId('exp-url-messages');
  await expect(box).toBeVisible();
  return { watch, box };
}

const job = (page) => page.evaluate(() => window.fourwsExperiments.job);
const urlAmp = (page) => page.evaluate(() => new URLSearchParams(location.search).get('amp'));

test('the amplitude field shows the amplitude in force and says what it corrected, with the range', async ({ page, baseURL }) => {
  // Regression: "abc" and an empty field were put back, 100, 1e999 and 5.0001 became 5°, −5 and
  // 0.05 became 0.1°, all without a word, and 2.345 stayed in the field while the model used 2.35°.
  const watch = await watchPage(page, baseURL);
  await page.goto('./experiments.html?amp=1.5');
  await waitReady(page, watch);
  const amp = page.getByTestId('exp-amplitude');
  const box = page.getByTestId('exp-url-messages');
  await expect(box).toBeHidden();
  for (const [typed, inForce, says] of [
    ['abc', 1.5, 'Amplitude: not a number from 0.1 to 5°; kept 1.5°.'],
    ['', 1.5, 'Amplitude: not a number from 0.1 to 5°; kept 1.5°.'],
    ['100', 5, 'Amplitude 100° is outside 0.1 to 5°: set to 5°.'],
    ['1e308', 5, 'Amplitude 1e308° is outside 0.1 to 5°: set to 5°.'],
    // Too large for a double: Chromium's field reads it as empty, the value typed before it stays
    // (not the 1° its first digit set while typing).
    ['1e999', 5, 'Amplitude: not a number from 0.1 to 5°; kept 5°.'],
    ['-5', 0.1, 'Amplitude −5° is outside 0.1 to 5°: set to 0.1°.'],
    ['5.0001', 5, 'Amplitude 5.0001° is outside 0.1 to 5°: set to 5°.'],
    ['0.05', 0.1, 'Amplitude 0.05° is outside 0.1 to 5°: set to 0.1°.'],
    ['2.345', 2.35, 'Amplitude 2.345° rounded to 2.35° (0.1 to 5°, to two decimals).'],
  ]) {
    await amp.fill('');
    if (typed) await amp.pressSequentially(typed); // (fill refuses "abc" in a number field)
    await amp.press('Enter');
    await expect(amp, typed).toHaveValue(String(inForce));
    await expect(box, typed).toBeVisible();
    await expect(box, typed).toContainText('A setting was corrected:');
    await expect(box, typed).toContainText(says);
    await waitReady(page, watch);
    expect((await job(page)).amplitudeDeg, typed).toBe(inForce);
    await expect.poll(() => urlAmp(page), typed).toBe(String(inForce));
    // The field's own shown value is the one in force: another Enter changes nothing.
    await amp.press('Enter');
    await expect(amp, typed).toHaveValue(String(inForce));
  }
  // A value in range is taken as typed, and the earlier correction is old news.
  await amp.fill('3.5');
  await amp.press('Enter');
  await expect(box).toBeHidden();
  await waitReady(page, watch);
  expect((await job(page)).amplitudeDeg).toBe(3.5);
  watch.expectClean();
});

test('the address: a key given twice and a key the page does not know are named', async ({ page, baseURL }) => {
  // Regression: ?kl=0.1&kl=0.2, speed=10&speed=30 and foo=1 were each ignored without a word.
  const { watch, box } = await openWithNotices(page, baseURL, '?kl=0.1&kl=0.2&speed=10&speed=30&speed=40&foo=1&input=saw');
  await expect(box).toContainText('Some settings in the address could not be used:');
  await expect(box).toContainText('kl is given 2 times; using the first ("0.1")');
  await expect(box).toContainText('speed is given 3 times; using the first ("10")');
  await expect(box).toContainText('"foo" is not a setting of this page (its settings: input, speed, amp, preset, kl, method); ignored');
  await expect(box, 'a key given once has nothing to say').not.toContainText('input is given');
  expect(await job(page)).toMatchObject({ input: 'saw', speed: 10, kls: [-0.3, 0, 0.3, 0.1] });
  watch.expectClean();
});

test('the address: a rounded amplitude and a ratio rounded onto one already compared are named', async ({ page, baseURL }) => {
  // Regression: amp=0.104 became 0.1° and kl=0.0001, kl=0.3004 vanished into 0 and +0.3, silently.
  const { watch, box } = await openWithNotices(page, baseURL, '?amp=0.104&kl=0.0001,0.3004,-0.2004,-0.2');
  for (const said of ['amp="0.104" rounded to 0.1° (amplitudes from 0.1 to 5° are kept to two decimals)',
    'kl entry "0.0001" rounded to 0 (three decimals), which is already compared',
    'kl entry "0.3004" rounded to 0.3 (three decimals), which is already compared',
    'kl entry "-0.2004" rounded to −0.2 (three decimals)']) await expect(box).toContainText(said);
  // An exact repeat loses nothing: no message of its own.
  await expect(box.locator('li')).toHaveCount(4);
  await expect(page.getByTestId('exp-amplitude')).toHaveValue('0.1');
  expect(await job(page)).toMatchObject({ amplitudeDeg: 0.1, kls: [-0.3, 0, 0.3, -0.2] });
  watch.expectClean();
});

test('the address: hex, binary and octal are not numbers; the page\'s own minus sign is', async ({ page, baseURL }) => {
  // Regression: Number() read speed=0x1e as 30 m/s, and kl=−0.5 (as the page prints it) was refused.
  const { watch, box } = await openWithNotices(page, baseURL, '?speed=0x1e&amp=0b11&kl=0o1,−0.5,0x1');
  for (const said of ['speed="0x1e" is not a number from 5 to 40 m/s; using 20', 'amp="0b11" is not a number from 0.1 to 5°; using 2',
    'kl entry "0o1" is not a ratio from −1 to 1; left out', 'kl entry "0x1" is not a ratio from −1 to 1; left out']) {
    await expect(box).toContainText(said);
  }
  await expect(box).not.toContainText('−0.5');
  expect(await job(page)).toMatchObject({ speed: 20, amplitudeDeg: 2, kls: [-0.3, 0, 0.3, -0.5] });
  await expect(page.getByTestId('exp-kl-list')).toContainText('Kl = −0.5 (negative phase, added)');
  watch.expectClean();
});
