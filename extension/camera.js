// The camera permission page: the offscreen document cannot show the
// browser's permission prompt, so this tab asks once; the permission then
// holds for the whole extension and the service worker starts again.

/** The page's element of that id (camera.html has each one used here). @param {string} id @returns {any} */
const $ = (id) => document.getElementById(id);

async function ask() {
  try {
    const stream = await navigator.mediaDevices.getUserMedia({ video: true, audio: false });
    for (const t of stream.getTracks()) t.stop();
    $('state').textContent = 'Thank you: the pointer is starting. This tab closes now.';
    await chrome.runtime.sendMessage({ type: 'fm-camera-granted' });
    window.close();
  } catch (/** @type {any} */ e) {
    $('state').textContent =
      e.name === 'NotAllowedError'
        ? 'The camera was not allowed. Press "Allow the camera" to be asked again, or allow it in the address bar (the camera icon).'
        : `The camera could not be opened (${e.name}): is another program using it?`;
  }
}

$('ask').addEventListener('click', ask);
ask();
