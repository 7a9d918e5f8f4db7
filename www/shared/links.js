// @ts-check
/**
 * Links to a setup: the playground's address with the setup in its hash, and the
 * embed code (the widget's script tag and a `<smcts-dogfight>` element) that a
 * teacher pastes into a course page. Both are relative to the folder widget.js and
 * index.html are in (this module's parent), so they point wherever the files are served.
 */

const HERE = new URL('../', import.meta.url).href;

/**
 * The playground's address for a setup string (the URL-hash syntax).
 * @param {string} setup
 * @param {string} [base] the folder's URL (default: this module's)
 */
export function playgroundLink(setup, base = HERE) {
  const url = new URL('index.html', base);
  url.hash = setup.replace(/^#/, '');
  return url.href;
}

/** Text for an HTML attribute value in double quotes. */
function attr(text) {
  return text.replace(/&/g, '&amp;').replace(/"/g, '&quot;').replace(/</g, '&lt;').replace(/>/g, '&gt;');
}

/**
 * The embed code of a setup: the module script and an autoplaying widget with the
 * arena and the minimal controls.
 * @param {string} setup
 * @param {string} [base]
 */
export function embedCode(setup, base = HERE) {
  const script = new URL('widget.js', base).href;
  const text = setup.replace(/^#/, '');
  return `<script type="module" src="${attr(script)}"></script>\n`
    + `<smcts-dogfight${text ? ` setup="${attr(text)}"` : ''} autoplay controls="minimal" show="arena"></smcts-dogfight>`;
}
