#include "hydroleg/contact/contact_laws.h"

#include "hydroleg/contact/ground_contact.h"
#include "hydroleg/contact/hunt_crossley.h"
#include "hydroleg/contact/kelvin_voigt.h"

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

std::vector<std::string> contactLawNames() {
    std::vector<std::string> names;
    for (const ContactLawEntry& e : contactLaws()) names.push_back(e.name);
    return names;
}

const ContactLawEntry& contactLaw(const std::string& name) {
    for (const ContactLawEntry& e : contactLaws())
        if (e.name == name) return e;
    throw std::invalid_argument("contact: unknown law '" + name + "'");
}

}  // namespace hydroleg
