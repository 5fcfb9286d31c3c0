// The script of the results page (results_page.h), embedded in each index.html after the viewer.
// Every <model-viewer data-geometry=NAME> is given NAME's GLB from the page's own data (a blob URL:
// the page is opened from a file, where fetching a neighbouring file is refused). A view with
// data-texture=OTHER is a transfer hybrid: once the geometry is loaded, each of its chart
// materials takes the image (and alpha mode) of OTHER's material of the same name, read out of
// OTHER's GLB, which is what auv-transfer does with the chart-K.png files.
// window.auvnetPage counts the views, those shown and the failures, for tests and the curious.
'use strict';
(() => {
  const page = (window.auvnetPage = {views: 0, shown: 0, failures: []});
  const encoded = JSON.parse(document.getElementById('auvnet-models').textContent);
  const models = new Map();

  function bytesOf(base64) {
    const text = atob(base64);
    const bytes = new Uint8Array(text.length);
    for (let i = 0; i < text.length; ++i) bytes[i] = text.charCodeAt(i);
    return bytes;
  }

  // Material name -> {url of its base colour image, alphaMode}, from a binary glTF: a 12-byte
  // header, then the JSON chunk and the BIN chunk, each after an 8-byte length and type.
  function chartsOf(name, bytes) {
    const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
    if (view.getUint32(0, true) !== 0x46546c67) throw new Error(name + ': the embedded model is not a GLB');
    const jsonLength = view.getUint32(12, true);
    const gltf = JSON.parse(new TextDecoder().decode(bytes.subarray(20, 20 + jsonLength)));
    const bin = bytes.subarray(20 + jsonLength + 8);
    const charts = new Map();
    for (const material of gltf.materials || []) {
      const info = material.pbrMetallicRoughness && material.pbrMetallicRoughness.baseColorTexture;
      if (!info) continue;
      const image = gltf.images[gltf.textures[info.index].source];
      const span = gltf.bufferViews[image.bufferView];
      const begin = span.byteOffset || 0;
      const blob = new Blob([bin.subarray(begin, begin + span.byteLength)], {type: image.mimeType});
      charts.set(material.name, {url: URL.createObjectURL(blob), alphaMode: material.alphaMode || 'OPAQUE'});
    }
    return charts;
  }

  function model(name) {
    if (!models.has(name)) {
      if (!(name in encoded)) throw new Error(name + ': no model embedded in the page');
      const bytes = bytesOf(encoded[name]);
      const url = URL.createObjectURL(new Blob([bytes], {type: 'model/gltf-binary'}));
      models.set(name, {url, bytes, charts: null});
    }
    return models.get(name);
  }

  async function dress(viewer, texture) {
    const source = model(texture);
    if (!source.charts) source.charts = chartsOf(texture, source.bytes);
    for (const material of viewer.model.materials) {
      const chart = source.charts.get(material.name);
      if (!chart) throw new Error(texture + ' has no chart image for material ' + material.name);
      const image = await viewer.createTexture(chart.url);
      material.pbrMetallicRoughness.baseColorTexture.setTexture(image);
      material.setAlphaMode(chart.alphaMode);
    }
  }

  function fail(viewer, message) {
    page.failures.push(message);
    viewer.classList.add('failed');
    viewer.setAttribute('title', message);
    console.error('auvnet page: ' + message);
  }

  for (const viewer of document.querySelectorAll('model-viewer[data-geometry]')) {
    page.views += 1;
    const geometry = viewer.dataset.geometry;
    const texture = viewer.dataset.texture;
    const what = texture ? geometry + ' in ' + texture + "'s texture" : geometry;
    viewer.addEventListener('error', (event) => fail(viewer, what + ': ' + JSON.stringify(event.detail)));
    viewer.addEventListener('load', async () => {
      try {
        if (texture) await dress(viewer, texture);
        viewer.classList.add('shown');
        page.shown += 1;
      } catch (error) {
        fail(viewer, what + ': ' + error.message);
      }
    }, {once: true});
    try {
      viewer.src = model(geometry).url;
    } catch (error) {
      fail(viewer, what + ': ' + error.message);
    }
  }
})();
