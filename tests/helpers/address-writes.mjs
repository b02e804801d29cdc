// Counts the page's address writes (history.replaceState) from now on: watchAddressWrites(page)
// starts (or restarts) the count, addressWrites(page) reads it.

export async function watchAddressWrites(page) {
  await page.evaluate(() => {
    window.__addressWrites = 0;
    if (window.__addressWritesWrapped) return;
    window.__addressWritesWrapped = true;
    const replace = history.replaceState.bind(history);
    history.replaceState = (...args) => {
      window.__addressWrites++;
      return replace(...args);
    };
  });
}

export const addressWrites = (page) => page.evaluate(() => window.__addressWrites);
