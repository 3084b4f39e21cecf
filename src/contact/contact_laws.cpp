#include "hydroleg/contact/contact_laws.h"

#include "hydroleg/contact/ground_contact.h"
#include "hydroleg/contact/hunt_crossley.h"
#include "hydroleg/contact/kelvin_voigt.h"

#include "hydroleg/util/registry.h"

#include <stdexcept>

namespace hydroleg {

const std::vector<ContactLawEntry>& contactLaws() {
    static const std::vector<ContactLawEntry> laws = {
        zenerPadLaw(),
        kelvinVoigtLaw(),
        huntCrossleyLaw(),
    };
    return laws;
}

std::vector<std::string> contactLawNames() { return entryNames(contactLaws()); }

const ContactLawEntry& contactLaw(const std::string& name) {
    if (const ContactLawEntry* e = findEntry(contactLaws(), name)) return *e;
    throw std::invalid_argument("contact: unknown law '" + name + "'");
}

}  // namespace hydroleg
