package org.pddls.reasoning.kb.internal;

import org.semanticweb.owlapi.apibinding.OWLManager;
import org.semanticweb.owlapi.model.IRI;
import org.semanticweb.owlapi.model.MissingImportHandlingStrategy;
import org.semanticweb.owlapi.model.OWLOntologyLoaderConfiguration;
import org.semanticweb.owlapi.model.OWLOntologyManager;

/**
 * OWL API managers that never load anything by themselves. Imports are resolved by the knowledge base (its
 * catalog, folders and allowed prefixes) at the triple level, before the OWL API sees the merged graph, so
 * the OWL API's own import loading is switched off: every import IRI maps to a local file that does not exist
 * opened ({@code urn:}), and a missing import is silently skipped.
 */
public final class OfflineOwlApi {

  /** The IRIs of the ontologies PDDLS creates in a manager (bridged graphs, extra facts). */
  public static final String OWN_ONTOLOGIES = "urn:pddls:owl:";

  private static final IRI NOWHERE = IRI.create("file:///pddls-owl-api-never-loads-imports/none.owl");

  private OfflineOwlApi() {}

  public static OWLOntologyManager manager() {
    OWLOntologyManager m = OWLManager.createOWLOntologyManager();
    m.getIRIMappers().clear();
    // The ontologies PDDLS makes itself (urn:pddls:owl:...) keep their own IRI as document IRI: mapped to
    // NOWHERE like imports, a second one in the same manager would clash with the first one's document.
    m.getIRIMappers().add(iri -> iri.toString().startsWith(OWN_ONTOLOGIES) ? iri : NOWHERE);
    m.setOntologyLoaderConfiguration(loaderConfiguration(10_000));
    return m;
  }

  public static OWLOntologyLoaderConfiguration loaderConfiguration(int entityExpansionLimit) {
    return new OWLOntologyLoaderConfiguration()
        .setMissingImportHandlingStrategy(MissingImportHandlingStrategy.SILENT)
        .setFollowRedirects(false)
        .setEntityExpansionLimit(Integer.toString(entityExpansionLimit))
        .setReportStackTraces(false);
  }
}
