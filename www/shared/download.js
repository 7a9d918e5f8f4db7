// @ts-check
/** Saving what the page makes (a study's JSON or CSV, a chart's PNG) as a file. */

/**
 * Saves a blob as `filename` through a temporary `<a download>`; the object URL is
 * revoked once the click has started the download.
 * @param {Blob} blob
 * @param {string} filename
 */
export function downloadBlob(blob, filename) {
  const url = URL.createObjectURL(blob);
  const a = document.createElement('a');
  a.href = url;
  a.download = filename;
  a.rel = 'noopener';
  a.hidden = true;
  document.body.append(a);
  a.click();
  a.remove();
  // Revoking synchronously can cancel the download in some browsers: wait a moment.
  setTimeout(() => URL.revokeObjectURL(url), 1000);
}
