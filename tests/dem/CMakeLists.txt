bedshear_test(dem tests_contact_law.cpp tests_neighbour_list.cpp tests_contacts.cpp
              tests_hard_cases.cpp)
