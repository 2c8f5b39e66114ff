package org.pddls.examples.robotcell;

import java.util.Locale;

/**
 * A pillar or a hole as perception reports it: a name, its kind (a class of the common-sense ontology, such
 * as {@code CylindricalPillar}) and its size.
 */
public record CellObject(String name, String kind, double size) {

  public static final String OBJECTS = "uri:cril/demo2/";
  public static final String SHAPES = "uri:cril/shapes#";

  public boolean isPillar() {
    return kind.endsWith("Pillar");
  }

  public String iri() {
    return OBJECTS + name;
  }

  /** The perception's triples about it, in Turtle. */
  String turtle() {
    return String.format(Locale.ROOT, "<%s> a <%s%s> ; <%ssize> %.1f .%n", iri(), SHAPES, kind, SHAPES, size);
  }
}
