package org.pddls.bench.generate;

import java.util.ArrayList;
import java.util.List;
import java.util.Random;
import org.apache.jena.datatypes.xsd.XSDDatatype;
import org.apache.jena.graph.Graph;
import org.apache.jena.graph.GraphMemFactory;
import org.apache.jena.graph.Node;
import org.apache.jena.graph.NodeFactory;
import org.apache.jena.graph.Triple;
import org.apache.jena.riot.Lang;
import org.apache.jena.riot.RDFParser;
import org.apache.jena.vocabulary.RDF;

/**
 * The scaled pegs-and-holes scenario: N pillars and N holes, each of one of three section shapes (circle,
 * square, equilateral triangle) and of a size 1–9, drawn from a seeded random generator, over IBM's
 * T-box (section shapes stated on the classes) with IBM's SPARQL rule, a SHACL-AF variant of it, and a
 * pair shape. The object IRIs are sequential ({@code uri:cril/scaled/Pillar_1, ...}). Deterministic for a
 * seed; {@link #expectedInsertable()} counts the facts independently, in plain Java.
 */
public final class PegsAndHolesGenerator {

  /** Which rule the knowledge carries for {@code insertable}. */
  public enum Rule { SPARQL, SHACL_RULE, PAIR_SHAPE }

  public static final String SHAPES = "uri:cril/shapes#";
  public static final String INSERTABLE = "uri:cril/action/insertable";
  private static final String[] KINDS = {"Cylindrical", "Square", "Triangular"};

  private record Item(Node iri, int kind, int size) {}

  private final List<Item> pillars = new ArrayList<>();
  private final List<Item> holes = new ArrayList<>();

  public PegsAndHolesGenerator(int n, long seed) {
    Random random = new Random(seed);
    for (int i = 1; i <= n; i++) {
      pillars.add(new Item(NodeFactory.createURI("uri:cril/scaled/Pillar_" + i), random.nextInt(3),
          1 + random.nextInt(9)));
      holes.add(new Item(NodeFactory.createURI("uri:cril/scaled/Hole_" + i), random.nextInt(3),
          1 + random.nextInt(9)));
    }
  }

  public List<Node> pillars() {
    return pillars.stream().map(Item::iri).toList();
  }

  public List<Node> holes() {
    return holes.stream().map(Item::iri).toList();
  }

  /** The number of (pillar, hole) pairs of the same shape with the pillar no larger: counted directly. */
  public long expectedInsertable() {
    long[][] holesBySize = new long[3][10];
    for (Item h : holes) {
      holesBySize[h.kind()][h.size()]++;
    }
    long count = 0;
    for (Item p : pillars) {
      for (int s = p.size(); s <= 9; s++) {
        count += holesBySize[p.kind()][s];
      }
    }
    return count;
  }

  /** T-box, objects and the chosen rule, in a graph of {@code graphFactory}'s making. */
  public Graph knowledge(Rule rule, Graph into) {
    RDFParser.fromString(TBOX + switch (rule) {
      case SPARQL -> SPARQL_RULE;
      case SHACL_RULE -> SHACL_RULE;
      case PAIR_SHAPE -> PAIR_SHAPE;
    }, Lang.TURTLE).parse(into);
    Node size = NodeFactory.createURI(SHAPES + "size");
    for (List<Item> items : List.of(pillars, holes)) {
      String suffix = items == pillars ? "Pillar" : "Hole";
      for (Item it : items) {
        into.add(Triple.create(it.iri(), RDF.type.asNode(),
            NodeFactory.createURI(SHAPES + KINDS[it.kind()] + suffix)));
        into.add(Triple.create(it.iri(), size,
            NodeFactory.createLiteralDT(it.size() + ".0", XSDDatatype.XSDdecimal)));
      }
    }
    return into;
  }

  public Graph knowledge(Rule rule) {
    return knowledge(rule, GraphMemFactory.createGraphMem2Basic());
  }

  private static final String TBOX = """
      @prefix rdfs: <http://www.w3.org/2000/01/rdf-schema#> .
      @prefix owl: <http://www.w3.org/2002/07/owl#> .
      @prefix sh: <http://www.w3.org/ns/shacl#> .
      @prefix xsd: <http://www.w3.org/2001/XMLSchema#> .
      @prefix pddl: <uri:pddl#> .
      @prefix pddls: <uri:pddls#> .
      @prefix s: <uri:cril/shapes#> .
      @prefix a: <uri:cril/action/> .
      s:Hole a owl:Thing . s:Pillar rdfs:subClassOf owl:Thing .
      s:CylindricalPillar s:sectionShape s:Circle ; rdfs:subClassOf s:Pillar .
      s:SquarePillar s:sectionShape s:Square ; rdfs:subClassOf s:Pillar .
      s:TriangularPillar s:sectionShape s:EquilateralTriangle ; rdfs:subClassOf s:Pillar .
      s:CylindricalHole s:sectionShape s:Circle ; rdfs:subClassOf s:Hole .
      s:SquareHole s:sectionShape s:Square ; rdfs:subClassOf s:Hole .
      s:TriangularHole s:sectionShape s:EquilateralTriangle ; rdfs:subClassOf s:Hole .
      s:prefixes a owl:Ontology ;
        sh:declare [ sh:prefix "s" ; sh:namespace "uri:cril/shapes#"^^xsd:anyURI ] ,
                   [ sh:prefix "a" ; sh:namespace "uri:cril/action/"^^xsd:anyURI ] ,
                   [ sh:prefix "pddl" ; sh:namespace "uri:pddl#"^^xsd:anyURI ] ,
                   [ sh:prefix "rdfs" ; sh:namespace "http://www.w3.org/2000/01/rdf-schema#"^^xsd:anyURI ] .
      """;

  /** IBM's rule, as hole_onto.ttl writes it. */
  private static final String SPARQL_RULE = """
      a:insertable pddls:establishedWith \"\"\"PREFIX rdfs: <http://www.w3.org/2000/01/rdf-schema#>
        PREFIX cril_shapes: <uri:cril/shapes#>
        SELECT DISTINCT ?pillar ?hole
        WHERE {
          ?pillar a ?pillar_type .
          ?pillar_type rdfs:subClassOf cril_shapes:Pillar .
          ?pillar cril_shapes:size ?pillar_size .
          ?pillar_type cril_shapes:sectionShape ?section_shape .
          ?hole a ?hole_type .
          ?hole_type rdfs:subClassOf cril_shapes:Hole .
          ?hole cril_shapes:size ?hole_size .
          ?hole_type cril_shapes:sectionShape ?section_shape .
          FILTER (?hole_size >= ?pillar_size)
        }\"\"\"@sparql .
      """;

  private static final String SHACL_RULE = """
      a:insertable pddls:establishedWith s:InsertableRule .
      s:InsertableRule a sh:NodeShape ; sh:targetClass s:Pillar ;
        sh:rule [ a sh:SPARQLRule ; sh:prefixes s:prefixes ; sh:construct \"\"\"
          CONSTRUCT { $this a:insertable ?hole }
          WHERE {
            $this a/s:sectionShape ?shape ; s:size ?pillarSize .
            ?hole a ?holeType . ?holeType rdfs:subClassOf s:Hole ; s:sectionShape ?shape .
            ?hole s:size ?holeSize .
            FILTER (?pillarSize <= ?holeSize)
          }\"\"\" ] .
      """;

  private static final String PAIR_SHAPE = """
      a:insertable pddls:establishedWith s:InsertableConstraint .
      s:InsertableConstraint a sh:NodeShape ; sh:targetClass pddl:parameters ;
        sh:sparql [ sh:prefixes s:prefixes ; sh:select \"\"\"
          SELECT $this WHERE {
            $this pddl:param1 ?pillar ; pddl:param2 ?hole .
            FILTER NOT EXISTS {
              ?pillar a/s:sectionShape ?shape ; s:size ?pillarSize .
              ?hole a/s:sectionShape ?shape ; s:size ?holeSize .
              FILTER (?pillarSize <= ?holeSize)
            }
          }\"\"\" ] .
      """;
}
