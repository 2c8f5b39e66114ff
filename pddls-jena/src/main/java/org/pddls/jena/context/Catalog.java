package org.pddls.jena.context;

import java.io.IOException;
import java.net.URI;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import javax.xml.XMLConstants;
import javax.xml.parsers.DocumentBuilder;
import javax.xml.parsers.DocumentBuilderFactory;
import javax.xml.parsers.ParserConfigurationException;
import org.pddls.core.diag.Diagnostic;
import org.pddls.core.model.SourceSpan;
import org.pddls.jena.context.internal.Iris;
import org.w3c.dom.Element;
import org.w3c.dom.NodeList;
import org.xml.sax.SAXException;

/**
 * An OASIS XML catalog ({@code catalog-v001.xml}, the format Protégé and the OWL API use for imports) read
 * for its {@code <uri name="IRI" uri="file"/>} and {@code <rewriteURI uriStartString="IRI-prefix"
 * rewritePrefix="folder/"/>} entries. Targets are local files, relative to the catalog's folder. The parser
 * refuses DOCTYPEs, so no entity or DTD is ever resolved (no XXE).
 */
public final class Catalog {

  private static final Catalog EMPTY = new Catalog(Map.of(), Map.of());

  private final Map<String, Path> exact;
  private final Map<String, Path> rewrites;

  private Catalog(Map<String, Path> exact, Map<String, Path> rewrites) {
    this.exact = exact;
    this.rewrites = rewrites;
  }

  public static Catalog empty() {
    return EMPTY;
  }

  public static Catalog read(Path file) {
    SourceSpan where = SourceSpan.at(file.toString(), 0, 0);
    Path folder = file.toAbsolutePath().normalize().getParent();
    org.w3c.dom.Document xml;
    try (var in = Files.newInputStream(file)) {
      xml = secureBuilder().parse(in);
    } catch (IOException | SAXException | ParserConfigurationException e) {
      throw new ContextException(
          Diagnostic.error(
              where,
              "catalog-unreadable",
              "cannot read the context catalog: " + e.getMessage(),
              "give an OASIS XML catalog (catalog-v001.xml) without DOCTYPE"));
    }
    Map<String, Path> exact = new LinkedHashMap<>();
    Map<String, Path> rewrites = new LinkedHashMap<>();
    List<Diagnostic> problems = new ArrayList<>();
    collect(xml.getElementsByTagNameNS("*", "uri"), "name", "uri", folder, exact, problems, where);
    collect(
        xml.getElementsByTagNameNS("*", "rewriteURI"),
        "uriStartString",
        "rewritePrefix",
        folder,
        rewrites,
        problems,
        where);
    if (!problems.isEmpty()) {
      throw new ContextException(problems);
    }
    return new Catalog(Map.copyOf(exact), Map.copyOf(rewrites));
  }

  /** The local file for an IRI: an exact entry, else the longest matching rewrite. */
  public Optional<Path> lookup(String iri) {
    Path p = exact.get(iri);
    if (p != null) {
      return Optional.of(p);
    }
    String best = null;
    for (String prefix : rewrites.keySet()) {
      if (iri.startsWith(prefix) && (best == null || prefix.length() > best.length())) {
        best = prefix;
      }
    }
    if (best == null) {
      return Optional.empty();
    }
    Path folder = rewrites.get(best);
    Path target = folder.resolve(iri.substring(best.length())).normalize();
    return target.startsWith(folder) ? Optional.of(target) : Optional.empty();
  }

  private static void collect(
      NodeList nodes,
      String keyAttr,
      String targetAttr,
      Path folder,
      Map<String, Path> into,
      List<Diagnostic> problems,
      SourceSpan where) {
    for (int i = 0; i < nodes.getLength(); i++) {
      Element e = (Element) nodes.item(i);
      String key = e.getAttribute(keyAttr);
      String target = e.getAttribute(targetAttr);
      Path path = localTarget(target, folder);
      if (key.isEmpty() || path == null) {
        problems.add(
            Diagnostic.error(
                where,
                "catalog-entry",
                "catalog entry <" + e.getLocalName() + " " + keyAttr + "=\"" + key + "\" " + targetAttr
                    + "=\"" + target + "\"> is not a mapping to a local file",
                "catalog targets are file names relative to the catalog or file: IRIs"));
      } else {
        into.put(key, path);
      }
    }
  }

  private static Path localTarget(String target, Path folder) {
    if (target.isEmpty()) {
      return null;
    }
    try {
      if (Iris.hasScheme(target)) {
        URI uri = URI.create(target);
        return "file".equalsIgnoreCase(uri.getScheme()) ? Path.of(uri).normalize() : null;
      }
      return folder.resolve(target).normalize();
    } catch (IllegalArgumentException e) {
      return null;
    }
  }

  private static DocumentBuilder secureBuilder() throws ParserConfigurationException {
    DocumentBuilderFactory f = DocumentBuilderFactory.newInstance();
    f.setNamespaceAware(true);
    f.setFeature("http://apache.org/xml/features/disallow-doctype-decl", true);
    f.setFeature("http://xml.org/sax/features/external-general-entities", false);
    f.setFeature("http://xml.org/sax/features/external-parameter-entities", false);
    f.setFeature(XMLConstants.FEATURE_SECURE_PROCESSING, true);
    f.setAttribute(XMLConstants.ACCESS_EXTERNAL_DTD, "");
    f.setAttribute(XMLConstants.ACCESS_EXTERNAL_SCHEMA, "");
    f.setXIncludeAware(false);
    f.setExpandEntityReferences(false);
    return f.newDocumentBuilder();
  }
}
