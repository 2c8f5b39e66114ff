"""Reads JSON-LD files with pyld or rdflib and writes each one's graph as N-Triples.

Usage: python3 jsonld_to_ntriples.py pyld|rdflib LIST
LIST names one input per line; the graph of IN goes to IN.<processor>.nt, and a file that cannot be read
gets IN.<processor>.err with the message instead. One process for every file keeps the test fast.
Exit status 3 when the processor's package is not installed.
"""
import sys


def main():
    processor, listing = sys.argv[1], sys.argv[2]
    try:
        if processor == 'pyld':
            from pyld import jsonld
            import json

            def refuse(url, options=None):
                raise ValueError(f'refused to load {url}: the documents carry their contexts')

            def to_ntriples(path):
                with open(path, encoding='utf-8') as f:
                    doc = json.load(f)
                return jsonld.to_rdf(doc, {'format': 'application/n-quads', 'base': 'urn:pddls:base/',
                                           'documentLoader': refuse})
        else:
            import rdflib

            def to_ntriples(path):
                g = rdflib.Graph()
                g.parse(path, format='json-ld', base='urn:pddls:base/')
                return g.serialize(format='nt')
    except ImportError as e:
        print(f'{processor} is not installed: {e}', file=sys.stderr)
        sys.exit(3)
    with open(listing, encoding='utf-8') as f:
        files = [line.strip() for line in f if line.strip()]
    for path in files:
        try:
            text = to_ntriples(path)
            with open(f'{path}.{processor}.nt', 'w', encoding='utf-8') as out:
                out.write(text)
        except Exception as e:  # one bad file must not hide the others
            with open(f'{path}.{processor}.err', 'w', encoding='utf-8') as out:
                out.write(f'{type(e).__name__}: {e}\n')


if __name__ == '__main__':
    main()
