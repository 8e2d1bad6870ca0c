// Who sent a chrome.runtime message. Every listener of the extension checks
// the sender before it acts (issue 28, finding 4): a content script runs
// inside web pages, so what it sends is taken only where a content script
// has a reason to send it (the service worker's fromPointerPage), never as
// the popup's, the offscreen document's or the service worker's word.

/**
 * Whether `sender` (a runtime.onMessage MessageSender) is this extension's
 * own page or worker `file` ('popup.html', 'offscreen.html',
 * 'service_worker.js', …): its URL is that file's. A content script's is
 * its page's, so it never is. `tabless`: and not in a tab (the offscreen
 * document, the service worker; the popup may be opened in one).
 */
export function sentBy(sender, file, { tabless = false } = {}) {
  if (sender.id !== chrome.runtime.id || (tabless && sender.tab)) return false;
  return (sender.url ?? '').split(/[?#]/)[0] === chrome.runtime.getURL(file);
}
