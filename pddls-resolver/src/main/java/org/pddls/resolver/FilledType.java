package org.pddls.resolver;

import org.pddls.reasoning.pipeline.Provenance;

/** An object's type filled from knowledge: the most specific bound type the knowledge entails. */
public record FilledType(String object, String objectIri, String type, String typeIri, Provenance provenance) {}
