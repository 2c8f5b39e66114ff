package org.pddls.reasoning.owl.internal.structural;

import java.util.List;
import java.util.Set;
import org.apache.jena.graph.Node;
import org.apache.jena.vocabulary.OWL2;
import org.apache.jena.vocabulary.RDF;
import org.apache.jena.vocabulary.RDFS;
import org.apache.jena.vocabulary.XSD;

/** The built-in IRIs the structural fragment reads, and the test for the built-in namespaces. */
final class Vocabulary {

  static final Node TYPE = RDF.type.asNode();
  static final Node SUB_CLASS_OF = RDFS.subClassOf.asNode();
  static final Node FIRST = RDF.first.asNode();
  static final Node REST = RDF.rest.asNode();
  static final Node NIL = RDF.nil.asNode();
  static final Node IMPORTS = OWL2.imports.asNode();
  static final Node THING = OWL2.Thing.asNode();
  static final Node NOTHING = OWL2.Nothing.asNode();
  static final Node CLASS = OWL2.Class.asNode();
  static final Node RDFS_CLASS = RDFS.Class.asNode();
  static final Node OBJECT_PROPERTY = OWL2.ObjectProperty.asNode();
  static final Node DATATYPE_PROPERTY = OWL2.DatatypeProperty.asNode();
  static final Node ANNOTATION_PROPERTY = OWL2.AnnotationProperty.asNode();
  static final Node NAMED_INDIVIDUAL = OWL2.NamedIndividual.asNode();
  static final Node ONTOLOGY = OWL2.Ontology.asNode();
  static final Node SAME_AS = OWL2.sameAs.asNode();
  static final Node EQUIVALENT_CLASS = OWL2.equivalentClass.asNode();
  static final Node DISJOINT_WITH = OWL2.disjointWith.asNode();
  static final Node SUB_PROPERTY_OF = RDFS.subPropertyOf.asNode();
  static final Node EQUIVALENT_PROPERTY = OWL2.equivalentProperty.asNode();
  static final Node INVERSE_OF = OWL2.inverseOf.asNode();
  static final Node DOMAIN = RDFS.domain.asNode();
  static final Node RANGE = RDFS.range.asNode();
  static final Node PROPERTY_CHAIN = OWL2.propertyChainAxiom.asNode();
  static final Node TOP_OBJECT_PROPERTY = OWL2.topObjectProperty.asNode();
  static final Node RESTRICTION = OWL2.Restriction.asNode();
  static final Node ON_PROPERTY = OWL2.onProperty.asNode();
  static final Node HAS_VALUE = OWL2.hasValue.asNode();
  static final Node HAS_SELF = OWL2.hasSelf.asNode();
  static final Node FUNCTIONAL = OWL2.FunctionalProperty.asNode();
  static final Node TRANSITIVE = OWL2.TransitiveProperty.asNode();
  static final Node SYMMETRIC = OWL2.SymmetricProperty.asNode();
  static final Node LITERAL = RDFS.Literal.asNode();

  /** The OWL API's built-in annotation properties that the fragment admits (OWL 2 RDF mapping, table 5). */
  static final Set<Node> ANNOTATIONS = Set.of(RDFS.label.asNode(), RDFS.comment.asNode(), RDFS.seeAlso.asNode(),
      RDFS.isDefinedBy.asNode(), OWL2.versionInfo.asNode());

  private static final List<String> BUILT_IN = List.of(RDF.getURI(), RDFS.getURI(), OWL2.getURI(), XSD.getURI());

  private Vocabulary() {}

  /** An IRI of the RDF, RDFS, OWL or XSD namespace. */
  static boolean builtIn(Node n) {
    if (!n.isURI()) {
      return false;
    }
    String iri = n.getURI();
    for (String ns : BUILT_IN) {
      if (iri.startsWith(ns)) {
        return true;
      }
    }
    return false;
  }

  /** An IRI outside the built-in namespaces: what may name a class, a property or an individual here. */
  static boolean own(Node n) {
    return n.isURI() && !builtIn(n);
  }
}
