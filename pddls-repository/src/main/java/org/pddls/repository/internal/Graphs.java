package org.pddls.repository.internal;

import java.io.ByteArrayOutputStream;
import java.nio.charset.StandardCharsets;
import org.apache.jena.graph.Graph;
import org.apache.jena.riot.Lang;
import org.apache.jena.riot.RDFDataMgr;
import org.apache.jena.riot.RDFFormat;

/** Graphs as text. */
public final class Graphs {

  private Graphs() {}

  public static String toNTriples(Graph graph) {
    ByteArrayOutputStream out = new ByteArrayOutputStream();
    RDFDataMgr.write(out, graph, Lang.NTRIPLES);
    return out.toString(StandardCharsets.UTF_8);
  }

  public static String toTurtle(Graph graph) {
    ByteArrayOutputStream out = new ByteArrayOutputStream();
    RDFDataMgr.write(out, graph, RDFFormat.TURTLE_PRETTY);
    return out.toString(StandardCharsets.UTF_8);
  }
}
