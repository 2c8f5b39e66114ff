// Reads JSON-LD files with jsonld.js and writes each one's graph as N-Triples.
//
// Usage: node jsonld_to_ntriples.js MODULE-DIR LIST
// MODULE-DIR is the installed jsonld package (.../node_modules/jsonld); LIST names one input per line. The
// graph of IN goes to IN.jsonld-js.nt, or the message to IN.jsonld-js.err. One process for every file.
// The document loader refuses every fetch: the documents carry their contexts.
const fs = require('fs');
const jsonld = require(process.argv[2]);
const files = fs.readFileSync(process.argv[3], 'utf8').split('\n').map(s => s.trim()).filter(s => s);
const refuse = async url => { throw new Error('refused to load ' + url); };
(async () => {
  for (const path of files) {
    try {
      const doc = JSON.parse(fs.readFileSync(path, 'utf8'));
      const nquads = await jsonld.toRDF(doc, {format: 'application/n-quads', base: 'urn:pddls:base/', documentLoader: refuse});
      fs.writeFileSync(path + '.jsonld-js.nt', nquads);
    } catch (e) {
      fs.writeFileSync(path + '.jsonld-js.err', String(e && e.message || e) + '\n');
    }
  }
})();
