package org.pddls.reasoning.owl.structural;

import java.util.Random;

/**
 * Random small knowledge bases inside the structural fragment, as Turtle: class chains and cycles of
 * rdfs:subClassOf (some to owl:Thing), declared and undeclared classes, individuals typed (owl:Thing too),
 * classes punned as individuals and given property values, declared object and data properties with
 * assertions, undeclared predicates with IRI, literal and blank-node values, labels, literals of several
 * datatypes, an RDF list.
 */
final class RandomFragmentKnowledge {

  private static final String[] LITERALS = {"\"abc\"", "\"chat\"@fr", "42", "-7", "3.5", "2.0", "true",
      "\"1.5E3\"^^xsd:double", "\"0\"^^xsd:boolean", "\"+12\"^^xsd:integer", "\"uri:cril/shapes#\"^^xsd:anyURI"};

  private RandomFragmentKnowledge() {}

  static String of(long seed) {
    Random r = new Random(seed);
    int classes = 2 + r.nextInt(7);
    int individuals = 1 + r.nextInt(8);
    StringBuilder t = new StringBuilder(BothPaths.TURTLE_PREFIXES);
    if (r.nextBoolean()) {
      t.append("<http://e.org/onto> a owl:Ontology ; rdfs:label \"random ").append(seed).append("\" ;\n")
          .append("  ex:declare [ ex:prefix \"s\" ; ex:namespace \"uri:cril/shapes#\"^^xsd:anyURI ] .\n");
    }
    for (int c = 0; c < classes; c++) {
      if (r.nextInt(3) == 0) {
        t.append("ex:C").append(c).append(" a owl:Class .\n");
      }
      int edges = r.nextInt(3);
      for (int e = 0; e < edges; e++) {
        int d = r.nextInt(classes + 1);
        t.append("ex:C").append(c).append(" rdfs:subClassOf ")
            .append(d == classes ? "owl:Thing" : "ex:C" + d).append(" .\n");
      }
      if (r.nextInt(4) == 0) {
        // A class punned as an individual with a value of an undeclared predicate (IBM's sectionShape).
        t.append("ex:C").append(c).append(" ex:shape ex:S").append(r.nextInt(3)).append(" .\n");
      }
      if (r.nextInt(4) == 0) {
        t.append("ex:C").append(c).append(" a owl:Thing .\n");
      }
    }
    boolean objectProperty = r.nextBoolean();
    boolean dataProperty = r.nextBoolean();
    if (objectProperty) {
      t.append("ex:rel a owl:ObjectProperty .\n");
    }
    if (dataProperty) {
      t.append("ex:val a owl:DatatypeProperty .\n");
    }
    if (r.nextBoolean()) {
      t.append("ex:note a owl:AnnotationProperty .\n");
    }
    for (int i = 0; i < individuals; i++) {
      String a = "ex:i" + i;
      if (r.nextBoolean()) {
        t.append(a).append(" a owl:NamedIndividual .\n");
      }
      int types = r.nextInt(3);
      for (int k = 0; k < types; k++) {
        t.append(a).append(" a ").append(r.nextInt(5) == 0 ? "owl:Thing" : "ex:C" + r.nextInt(classes)).append(" .\n");
      }
      if (objectProperty && r.nextBoolean()) {
        t.append(a).append(" ex:rel ex:i").append(r.nextInt(individuals)).append(" .\n");
      }
      if (dataProperty && r.nextBoolean()) {
        t.append(a).append(" ex:val ").append(LITERALS[r.nextInt(LITERALS.length)]).append(" .\n");
      }
      if (r.nextBoolean()) {
        t.append(a).append(" ex:size ").append(LITERALS[r.nextInt(LITERALS.length)]).append(" .\n");
      }
      if (r.nextInt(3) == 0) {
        t.append(a).append(" ex:near ex:i").append(r.nextInt(individuals)).append(" .\n");
      }
      if (r.nextInt(4) == 0) {
        t.append(a).append(" rdfs:label \"object ").append(i).append("\"@en ; ex:note \"n\" .\n");
      }
      if (r.nextInt(5) == 0) {
        t.append(a).append(" ex:path [ ex:list ( ex:i0 ex:C0 \"x\" ) ] .\n");
      }
    }
    return t.toString();
  }
}
