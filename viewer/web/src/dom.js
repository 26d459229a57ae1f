// Small DOM helpers.

/** A new element: `el('div', {class: 'x', text: '…'}, ...children)`. */
export function el(tag, attributes = {}, ...children) {
  const element = document.createElement(tag);
  for (const [name, value] of Object.entries(attributes)) {
    if (name === 'text') element.textContent = value;
    else element.setAttribute(name, value);
  }
  element.append(...children);
  return element;
}

/** Adds a stylesheet to the document. */
export function addStyle(css) {
  document.head.appendChild(el('style', { text: css }));
}

/** Seconds as text, `1.250 s`. */
export function formatSeconds(t) {
  return `${t.toFixed(3)} s`;
}
