package org.pddls.bench.timing;

import java.io.ByteArrayOutputStream;
import java.io.StringReader;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.List;
import org.apache.jena.rdf.model.Model;
import org.apache.jena.rdf.model.ModelFactory;
import org.apache.jena.riot.Lang;
import org.apache.jena.riot.RDFParser;
import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.pddls.core.diag.ErrorHandler;
import org.pddls.core.model.PddlDocument;
import org.pddls.jena.json.Examples;
import org.pddls.jena.json.PddlJson;
import org.pddls.jena.rdf.PddlRdf;

/** Where the time of the corpus round trips goes, phase by phase (prints; run with -Pslow). */
@Tag("slow")
class RoundTripTimingTest {
  @Test
  void phases() {
    Assumptions.assumeTrue(Examples.corpusPresent(), "IPC corpus absent: skipped");
    List<Path> files = Examples.corpusFiles();
    PddlRdf rdf = PddlRdf.create();
    PddlJson json = PddlJson.create();
    long[] t = new long[7];
    long triples = 0;
    for (Path f : files) {
      long a = System.nanoTime();
      PddlDocument d = Examples.parse(f);
      long b = System.nanoTime();
      String js = json.toJson(d);
      json.read(js, "x", ErrorHandler.silent());
      long c = System.nanoTime();
      String ld = rdf.toJsonLdText(d);
      long e = System.nanoTime();
      Model m = rdf.jsonLdToRdf(ld, "x", ErrorHandler.silent());
      triples += m.size();
      long g = System.nanoTime();
      ByteArrayOutputStream out = new ByteArrayOutputStream();
      rdf.writeRdf(m, Lang.TURTLE, out);
      Model back = ModelFactory.createDefaultModel();
      RDFParser.create().source(new StringReader(out.toString(StandardCharsets.UTF_8))).lang(Lang.TURTLE).parse(back);
      long h = System.nanoTime();
      rdf.fromRdf(back, "x", ErrorHandler.silent());
      long i = System.nanoTime();
      t[0] += b - a; t[1] += c - b; t[2] += e - c; t[3] += g - e; t[4] += h - g; t[5] += i - h;
    }
    System.out.printf("files=%d triples=%d parse=%dms json-both-ways=%dms jsonld-build=%dms jsonld-to-rdf=%dms "
        + "turtle-write+read=%dms graph-walk=%dms%n", files.size(), triples, t[0] / 1000000, t[1] / 1000000,
        t[2] / 1000000, t[3] / 1000000, t[4] / 1000000, t[5] / 1000000);
  }
}
