package org.pddls.reasoning.owl.structural;

import java.util.Random;

/**
 * Random small knowledge bases that use the fragment's axioms together, as Turtle: subclass and equivalent
 * classes, disjointness, {@code owl:hasValue} and {@code owl:hasSelf} restrictions (as superclass and as
 * equivalent), sub-, equivalent and inverse properties, domains and ranges (classes and datatypes),
 * symmetric, transitive and functional properties, property chains (some through owl:topObjectProperty), and
 * individuals with classes, edges and data values. Some come out inconsistent, equate individuals or break
 * OWL 2 DL's restrictions: those must go to HermiT and give its answer or its error.
 */
final class RandomHornKnowledge {

  private static final String[] VALUES = {"2.0", "3", "\"abc\"", "true", "1.5"};
  private static final String[] DATATYPES = {"xsd:decimal", "xsd:string", "rdfs:Literal", "xsd:integer"};

  private RandomHornKnowledge() {}

  static String of(long seed) {
    Random r = new Random(seed);
    int classes = 3 + r.nextInt(5);
    int properties = 2 + r.nextInt(3);
    int individuals = 2 + r.nextInt(6);
    StringBuilder t = new StringBuilder(BothPaths.TURTLE_PREFIXES + """
        ex:val a owl:DatatypeProperty .
        """);
    for (int p = 0; p < properties; p++) {
      t.append("ex:r").append(p).append(" a owl:ObjectProperty .\n");
    }
    for (int c = 0; c < classes; c++) {
      String cls = "ex:C" + c;
      t.append(cls).append(" a owl:Class .\n");
      if (r.nextInt(3) == 0) {
        t.append(cls).append(" rdfs:subClassOf ex:C").append(r.nextInt(classes)).append(" .\n");
      }
      if (r.nextInt(8) == 0) {
        t.append(cls).append(" owl:equivalentClass ex:C").append(r.nextInt(classes)).append(" .\n");
      }
      if (r.nextInt(14) == 0) {
        t.append(cls).append(" owl:disjointWith ex:C").append(r.nextInt(classes)).append(" .\n");
      }
      if (r.nextInt(3) == 0) {
        t.append(cls).append(r.nextBoolean() ? " rdfs:subClassOf" : " owl:equivalentClass")
            .append(" [ a owl:Restriction ; owl:onProperty ").append(property(r, properties))
            .append(" ; owl:hasValue ex:i").append(r.nextInt(individuals)).append(" ] .\n");
      }
      if (r.nextInt(6) == 0) {
        t.append(cls).append(r.nextBoolean() ? " rdfs:subClassOf" : " owl:equivalentClass")
            .append(" [ a owl:Restriction ; owl:onProperty ").append(property(r, properties))
            .append(" ; owl:hasSelf true ] .\n");
      }
    }
    for (int p = 0; p < properties; p++) {
      String prop = "ex:r" + p;
      switch (r.nextInt(12)) {
        case 0 -> t.append(prop).append(" rdfs:subPropertyOf ").append(property(r, properties)).append(" .\n");
        case 1 -> t.append(prop).append(" owl:inverseOf ").append(property(r, properties)).append(" .\n");
        case 2 -> t.append(prop).append(" owl:equivalentProperty ").append(property(r, properties)).append(" .\n");
        case 3 -> t.append(prop).append(" a owl:SymmetricProperty .\n");
        case 4 -> t.append(prop).append(" a owl:TransitiveProperty .\n");
        case 5 -> t.append(r.nextBoolean() ? prop + " a owl:FunctionalProperty .\n" : "");
        case 6 -> t.append(prop).append(" owl:propertyChainAxiom ( ").append(property(r, properties))
            .append(r.nextBoolean() ? " owl:topObjectProperty " : " ").append(property(r, properties)).append(" ) .\n");
        default -> { }
      }
      if (r.nextInt(3) == 0) {
        t.append(prop).append(" rdfs:domain ex:C").append(r.nextInt(classes)).append(" .\n");
      }
      if (r.nextInt(3) == 0) {
        t.append(prop).append(" rdfs:range ex:C").append(r.nextInt(classes)).append(" .\n");
      }
    }
    if (r.nextBoolean()) {
      t.append("ex:val rdfs:range ").append(DATATYPES[r.nextInt(DATATYPES.length)]).append(" .\n");
    }
    if (r.nextInt(5) == 0) {
      t.append("ex:val a owl:FunctionalProperty ; rdfs:domain ex:C").append(r.nextInt(classes)).append(" .\n");
    }
    for (int i = 0; i < individuals; i++) {
      String a = "ex:i" + i;
      t.append(a).append(" a owl:NamedIndividual .\n");
      if (r.nextInt(3) > 0) {
        t.append(a).append(" a ex:C").append(r.nextInt(classes)).append(" .\n");
      }
      int edges = r.nextInt(2) + (r.nextInt(4) == 0 ? 1 : 0);
      for (int e = 0; e < edges; e++) {
        t.append(a).append(" ").append(property(r, properties)).append(" ex:i").append(r.nextInt(individuals))
            .append(" .\n");
      }
      if (r.nextInt(3) == 0) {
        t.append(a).append(" ex:val ").append(VALUES[r.nextInt(VALUES.length)]).append(" .\n");
      }
    }
    return t.toString();
  }

  private static String property(Random r, int properties) {
    return "ex:r" + r.nextInt(properties);
  }
}
