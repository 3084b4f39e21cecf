// The contact laws by name, the values of the model's `contact.law`: for each, its own figures
// read from the model's contact block, their check, and its factory. A new law is its own file
// (a ContactLaw and its entry) and its line in the table of contact_laws.cpp; the model loader,
// the ground overrides and the force element find it here.
#pragma once

#include "hydroleg/contact/contact_law.h"
#include "hydroleg/io/yaml_check.h"

#include <memory>
#include <string>
#include <vector>

namespace hydroleg {

struct ContactParams;

struct ContactLawEntry {
    std::string name;  ///< its value of contact.law
    /// Reads the law's own figures from the model's contact block, after stiffness_N_per_m.
    void (*read)(YamlMap& contact, ContactParams& into);
    /// Throws std::invalid_argument naming the field when one of its figures is out of range.
    void (*validate)(const ContactParams& p);
    std::unique_ptr<ContactLaw> (*make)(const ContactParams& p);
};

/// Every law, the default (zener_pad) first.
const std::vector<ContactLawEntry>& contactLaws();
/// Their names, in that order (contact.law's choices).
std::vector<std::string> contactLawNames();
/// The law of that name; throws std::invalid_argument for an unknown one.
const ContactLawEntry& contactLaw(const std::string& name);

}  // namespace hydroleg
