package org.pddls.bench.resolve;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.math.BigDecimal;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.HashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import java.util.stream.Stream;

/**
 * IBM's {@code insertable} rule evaluated by hand, with neither Jena nor SPARQL: the expected facts of
 * a scaled pegs-and-holes knowledge file, read as plain N-Triples lines. The rule's meaning: a pillar and a
 * hole are insertable when their classes (subclasses of {@code Pillar} and {@code Hole}) state the same
 * section shape and the hole's size is at least the pillar's. Subclass chains are followed, so a deeper
 * hierarchy would still count; numbers compare as decimals, like SPARQL's {@code >=} on xsd:decimal.
 */
public final class InsertablePairs {

  private static final String SHAPES = "uri:cril/shapes#";
  private static final String TYPE = "http://www.w3.org/1999/02/22-rdf-syntax-ns#type";
  private static final String SUBCLASS = "http://www.w3.org/2000/01/rdf-schema#subClassOf";
  // One N-Triples statement: IRI or blank subject, IRI predicate, IRI, blank or literal object.
  private static final Pattern TRIPLE = Pattern.compile(
      "^(<[^>]*>|_:\\S+)\\s+<([^>]*)>\\s+(<[^>]*>|_:\\S+|\"((?:[^\"\\\\]|\\\\.)*)\"(?:\\^\\^<[^>]*>|@[A-Za-z0-9-]+)?)\\s*\\.\\s*$");

  private final Map<String, Set<String>> types = new HashMap<>();
  private final Map<String, Set<String>> superClasses = new HashMap<>();
  private final Map<String, String> sectionShape = new HashMap<>();
  private final Map<String, BigDecimal> size = new HashMap<>();

  private InsertablePairs() {}

  /** The insertable (pillar IRI, hole IRI) pairs that {@code ntriples} entails under the rule. */
  public static Set<List<String>> of(Path ntriples) {
    InsertablePairs kb = new InsertablePairs();
    try (Stream<String> lines = Files.lines(ntriples)) {
      lines.forEach(kb::read);
    } catch (IOException e) {
      throw new UncheckedIOException(e);
    }
    return kb.pairs();
  }

  private void read(String line) {
    if (line.isBlank() || line.startsWith("#")) {
      return;
    }
    Matcher m = TRIPLE.matcher(line);
    if (!m.matches()) {
      throw new IllegalArgumentException("not an N-Triples statement: " + line);
    }
    String s = iri(m.group(1));
    String p = m.group(2);
    String o = m.group(4) != null ? m.group(4) : iri(m.group(3));
    switch (p) {
      case TYPE -> types.computeIfAbsent(s, k -> new HashSet<>()).add(o);
      case SUBCLASS -> superClasses.computeIfAbsent(s, k -> new HashSet<>()).add(o);
      case SHAPES + "sectionShape" -> sectionShape.put(s, o);
      case SHAPES + "size" -> size.put(s, new BigDecimal(o));
      default -> { }
    }
  }

  private Set<List<String>> pairs() {
    List<String[]> pillars = new ArrayList<>();
    List<String[]> holes = new ArrayList<>();
    for (var e : types.entrySet()) {
      for (String type : e.getValue()) {
        String shape = sectionShape.get(type);
        if (shape == null || !size.containsKey(e.getKey())) {
          continue;
        }
        if (isSubclassOf(type, SHAPES + "Pillar")) {
          pillars.add(new String[] {e.getKey(), shape});
        }
        if (isSubclassOf(type, SHAPES + "Hole")) {
          holes.add(new String[] {e.getKey(), shape});
        }
      }
    }
    Set<List<String>> out = new HashSet<>();
    for (String[] p : pillars) {
      for (String[] h : holes) {
        if (p[1].equals(h[1]) && size.get(h[0]).compareTo(size.get(p[0])) >= 0) {
          out.add(List.of(p[0], h[0]));
        }
      }
    }
    return out;
  }

  /** Proper subclass, through any chain of rdfs:subClassOf (as the rule's {@code rdfs:subClassOf} after OWL). */
  private boolean isSubclassOf(String type, String ancestor) {
    Set<String> seen = new HashSet<>();
    List<String> todo = new ArrayList<>(superClasses.getOrDefault(type, Set.of()));
    while (!todo.isEmpty()) {
      String c = todo.remove(todo.size() - 1);
      if (c.equals(ancestor)) {
        return true;
      }
      if (seen.add(c)) {
        todo.addAll(superClasses.getOrDefault(c, Set.of()));
      }
    }
    return false;
  }

  private static String iri(String term) {
    return term.startsWith("<") ? term.substring(1, term.length() - 1) : term;
  }
}
