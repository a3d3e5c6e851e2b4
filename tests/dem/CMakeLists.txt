bedshear_test(dem tests_contact_law.cpp tests_contact_law_table.cpp tests_neighbour_list.cpp tests_contacts.cpp
              tests_hard_cases.cpp tests_spatial_order.cpp tests_kept_forces.cpp)
# The single-contact law is compiled here too, as in the dem module: without contraction, so that
# the batch-against-single-contact comparison is bit for bit on every instruction set.
target_compile_options(test_dem PRIVATE -ffp-contract=off)
