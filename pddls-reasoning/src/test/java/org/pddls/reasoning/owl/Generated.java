package org.pddls.reasoning.owl;

/** Generated knowledge for timing and timeout tests. */
public final class Generated {
  private static final String PREFIXES =
      "@prefix ex: <http://example.org/gen#> . @prefix owl: <http://www.w3.org/2002/07/owl#> . "
          + "@prefix rdfs: <http://www.w3.org/2000/01/rdf-schema#> .\n";

  private Generated() {}

  /**
   * A TBox HermiT needs a while for: every class has an existential successor and a disjunction of its
   * neighbours, with a functional property, so classification builds many large models.
   */
  public static String hardTBox(int n) {
    StringBuilder sb = new StringBuilder(PREFIXES);
    sb.append("ex:r a owl:ObjectProperty , owl:FunctionalProperty . ex:s a owl:ObjectProperty .\n");
    for (int i = 0; i < n; i++) {
      sb.append("ex:C").append(i).append(" a owl:Class ; rdfs:subClassOf [ a owl:Restriction ; owl:onProperty ex:s ; ")
          .append("owl:someValuesFrom [ owl:unionOf ( ex:C").append((i + 1) % n).append(" ex:C").append((i + 7) % n)
          .append(" ) ] ] , [ a owl:Restriction ; owl:onProperty ex:r ; owl:someValuesFrom ex:C").append((i * 3 + 1) % n)
          .append(" ] .\n");
    }
    return sb.toString();
  }

  /**
   * The stacking vocabulary with {@code n} sequentially numbered objects ({@code obj1, obj2, ...}), one in ten
   * a pyramid, each on the next.
   */
  public static String scene(int n) {
    StringBuilder sb = new StringBuilder();
    sb.append("@prefix st: <http://example.org/stacking#> .\n");
    for (int i = 1; i <= n; i++) {
      sb.append("st:obj").append(i).append(" a ").append(i % 10 == 0 ? "st:Pyramid" : "st:Object");
      if (i < n) {
        sb.append(" ; st:on st:obj").append(i + 1);
      }
      sb.append(" .\n");
    }
    return sb.toString();
  }
}
